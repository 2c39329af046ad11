#pragma once
/// \file
/// How much memory one input may make ggk allocate, checked before the allocation.

#include <cstdint>
#include <string_view>

namespace ggk {

/// Bytes ggk lets one input (a file header, a flag) ask for: the environment variable
/// GGK_MEMORY_LIMIT when set (bytes, or with a suffix K, M, G or T, powers of 1024), else half
/// the memory available when first asked (MemAvailable of /proc/meminfo; 4 GiB when unknown).
/// \throws InvalidArgument when GGK_MEMORY_LIMIT is set but not a size.
std::uint64_t MemoryBudget();

/// Refuses a request for `bytes` above MemoryBudget(): a MemoryEstimate of one part.
/// \throws ResourceExhausted naming N, M and GGK_MEMORY_LIMIT.
void CheckMemory(std::string_view what, std::uint64_t bytes);

}  // namespace ggk
