"""Helpers shared by the table scripts (scripts/pp_table.py, scripts/shapes_table.py)."""
import math


def paper_numbers(path):
    """The `name: number` lines of a paper file (experiments/paper_*.yaml) as a dict."""
    numbers = {}
    with open(path) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if ":" in line:
                key, value = line.split(":", 1)
                numbers[key.strip()] = float(value)
    return numbers


def summary(values, fmt):
    """'mean ± SE (n=N)' of the values with the given number format; '-' when there are none."""
    if not values:
        return "-"
    m = sum(values) / len(values)
    if len(values) == 1:
        return fmt % m + " (n=1)"
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))
    return (fmt + " ± " + fmt) % (m, sd / math.sqrt(len(values))) + " (n=%d)" % len(values)
