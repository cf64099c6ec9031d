#include "tarmac/train/checkpoint.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "tarmac/util/params.h"

namespace tarmac {
namespace {

constexpr int64_t kFormatVersion = 1;

torch::Tensor string_tensor(const std::string& s) {
  torch::Tensor t =
      torch::empty({static_cast<int64_t>(s.size())}, torch::kUInt8);
  std::memcpy(t.data_ptr<uint8_t>(), s.data(), s.size());
  return t;
}

std::string tensor_string(const torch::Tensor& t) {
  return std::string(reinterpret_cast<const char*>(t.data_ptr<uint8_t>()),
                     t.numel());
}

// LibTorch appends a multi-line C++ backtrace to its messages; users need only
// the reason.
std::string first_line(const char* what) {
  std::string text(what);
  return text.substr(0, std::min(text.find('\n'), size_t{200}));
}

void open_archive(const std::string& path,
                  torch::serialize::InputArchive* archive) {
  if (!std::filesystem::exists(path))
    throw InputError("checkpoint '" + path + "' does not exist");
  try {
    archive->load_from(path);
  } catch (const std::exception& e) {
    throw InputError(
        "checkpoint '" + path +
        "' is corrupt or not a tarmac checkpoint: " + first_line(e.what()));
  }
}

void open_archive_bytes(const std::string& bytes, const std::string& origin,
                        torch::serialize::InputArchive* archive) {
  try {
    archive->load_from(bytes.data(), bytes.size());
  } catch (const std::exception& e) {
    throw InputError(
        "checkpoint '" + origin +
        "' is corrupt or not a tarmac checkpoint: " + first_line(e.what()));
  }
}

void build_archive(Policy& policy, torch::optim::Optimizer* optimizer,
                   const CheckpointMeta& meta,
                   torch::serialize::OutputArchive* archive) {
  torch::serialize::OutputArchive model;
  policy->save(model);
  archive->write("model", model);
  if (optimizer != nullptr) {
    torch::serialize::OutputArchive optim;
    optimizer->save(optim);
    archive->write("optimizer", optim);
  }
  archive->write("format_version", torch::tensor(kFormatVersion));
  archive->write("update", torch::tensor(meta.update));
  archive->write("env_steps", torch::tensor(meta.env_steps));
  archive->write("config", string_tensor(meta.config_yaml));
}

CheckpointMeta read_meta(torch::serialize::InputArchive& archive,
                         const std::string& path) {
  CheckpointMeta meta;
  try {
    // A fresh tensor per key: reading into a defined tensor tries to resize its
    // storage.
    auto read = [&](const char* key) {
      torch::Tensor t;
      archive.read(key, t);
      return t;
    };
    const int64_t version = read("format_version").item<int64_t>();
    if (version != kFormatVersion) {
      throw InputError("checkpoint '" + path +
                       "' has unsupported format version " +
                       std::to_string(version));
    }
    meta.update = read("update").item<int64_t>();
    meta.env_steps = read("env_steps").item<int64_t>();
    meta.config_yaml = tensor_string(read("config"));
  } catch (const c10::Error& e) {
    throw InputError("checkpoint '" + path +
                     "' is missing its metadata (not a tarmac checkpoint): " +
                     std::string(e.what()).substr(0, 300));
  }
  return meta;
}

void load_state(torch::serialize::InputArchive& archive,
                const std::string& path, Policy& policy,
                torch::optim::Optimizer* optimizer) {
  try {
    torch::serialize::InputArchive model;
    archive.read("model", model);
    // torch's load also ignores stored modules the model lacks, so a
    // checkpoint of a larger model would load silently.
    std::set<std::string> known;
    for (const auto& c : policy->named_children()) known.insert(c.key());
    for (const auto& p : policy->named_parameters(false)) known.insert(p.key());
    for (const auto& b : policy->named_buffers(false)) known.insert(b.key());
    for (const std::string& key : model.keys()) {
      if (known.count(key) == 0) {
        throw InputError("checkpoint '" + path +
                         "' does not match the model of its config: it has '" +
                         key + "', which that model lacks");
      }
    }
    // torch's load replaces tensors whatever their shape, so check shapes
    // ourselves.
    std::vector<std::pair<std::string, std::vector<int64_t>>> expected;
    for (const auto& p : policy->named_parameters()) {
      expected.emplace_back(p.key(), p.value().sizes().vec());
    }
    policy->load(model);
    size_t i = 0;
    for (const auto& p : policy->named_parameters()) {
      if (p.value().sizes().vec() != expected[i].second) {
        throw InputError("checkpoint '" + path +
                         "' does not match the model of its config: "
                         "parameter '" +
                         p.key() + "' has another shape");
      }
      ++i;
    }
    if (optimizer != nullptr) {
      torch::serialize::InputArchive optim;
      archive.read("optimizer", optim);
      optimizer->load(optim);
    }
  } catch (const c10::Error& e) {
    throw InputError(
        "checkpoint '" + path +
        "' does not match the model of its config: " + first_line(e.what()));
  }
}

}  // namespace

void save_checkpoint(const std::string& path, Policy& policy,
                     torch::optim::Optimizer* optimizer,
                     const CheckpointMeta& meta) {
  torch::serialize::OutputArchive archive;
  build_archive(policy, optimizer, meta, &archive);
  const std::string tmp = path + ".tmp";
  archive.save_to(tmp);
  std::filesystem::rename(tmp, path);
}

std::string checkpoint_bytes(Policy& policy, torch::optim::Optimizer* optimizer,
                             const CheckpointMeta& meta) {
  torch::serialize::OutputArchive archive;
  build_archive(policy, optimizer, meta, &archive);
  std::ostringstream out;
  archive.save_to(out);
  return out.str();
}

CheckpointMeta read_checkpoint_meta(const std::string& path) {
  torch::serialize::InputArchive archive;
  open_archive(path, &archive);
  return read_meta(archive, path);
}

CheckpointMeta read_checkpoint_meta_bytes(const std::string& bytes,
                                          const std::string& origin) {
  torch::serialize::InputArchive archive;
  open_archive_bytes(bytes, origin, &archive);
  return read_meta(archive, origin);
}

void load_checkpoint(const std::string& path, Policy& policy,
                     torch::optim::Optimizer* optimizer) {
  torch::serialize::InputArchive archive;
  open_archive(path, &archive);
  load_state(archive, path, policy, optimizer);
}

bool load_initial_weights(const std::string& path, Policy& policy,
                          torch::optim::Optimizer* optimizer) {
  torch::serialize::InputArchive archive;
  open_archive(path, &archive);
  const std::vector<std::string> keys = archive.keys();
  const bool has_optimizer =
      std::find(keys.begin(), keys.end(), "optimizer") != keys.end();
  load_state(archive, path, policy, has_optimizer ? optimizer : nullptr);
  return has_optimizer && optimizer != nullptr;
}

void load_checkpoint_bytes(const std::string& bytes, const std::string& origin,
                           Policy& policy, torch::optim::Optimizer* optimizer) {
  torch::serialize::InputArchive archive;
  open_archive_bytes(bytes, origin, &archive);
  load_state(archive, origin, policy, optimizer);
}

}  // namespace tarmac
