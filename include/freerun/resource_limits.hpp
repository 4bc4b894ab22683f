#pragma once
// Memory limits of the mesher and the solvers (issue 27, item 5): before a mesh or a
// solver's fields are allocated, their memory is estimated from the cell count and
// compared with the limit, which is the machine's available memory (MemAvailable of
// /proc/meminfo) unless `--memory-limit` states one. An estimate beyond the limit is bad
// input: an InputError naming the file and keys that set the size, with the cell count
// and the estimate, unless `--allow-large` overrides.
#include <string>

namespace freerun {

/// Set the process's limit from `--memory-limit` ("8G", "512M", "2000000000"; "" for the
/// available memory) and `--allow-large`. Throws InputError naming the option.
void set_memory_limit(const std::string& text, bool allow_large);

/// The limit in bytes now in force, and where it comes from ("--memory-limit 8G",
/// "available memory").
double memory_limit_bytes();
std::string memory_limit_source();

/// Available memory of the machine, bytes (MemAvailable; 0 if unknown).
double available_memory_bytes();

/// Refuse (InputError(file, key, ...)) `cells` cells needing `bytes` when they exceed the
/// limit and `--allow-large` is not given. `what` names the allocation ("the mesh", "the
/// solver's fields").
void check_memory_estimate(double cells, double bytes, const std::string& what, const std::string& file,
                           const std::string& key);

/// "1.2 GB" and the like.
std::string format_bytes(double bytes);

}  // namespace freerun
