// Whole-file text I/O with errors that name the file.
#ifndef TARMAC_UTIL_FILE_IO_H_
#define TARMAC_UTIL_FILE_IO_H_

#include <string>

namespace tarmac {

// Replaces the file at `path` with `contents`; throws InputError naming the
// file if it cannot be written.
void write_text_file(const std::string& path, const std::string& contents);

// The whole contents of the file at `path`; throws InputError naming the file
// (with `what` describing it, e.g. "replay file") if it cannot be read.
std::string read_text_file(const std::string& path,
                           const std::string& what = "file");

}  // namespace tarmac

#endif  // TARMAC_UTIL_FILE_IO_H_
