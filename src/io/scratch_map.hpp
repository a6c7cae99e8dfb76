#pragma once
// Writable memory backed by an unlinked temporary file: for copies as long as a recording
// (ReturnScans), which in anonymous memory would grow the process with the recording. The
// kernel writes the pages back and may drop them like any mapped file's, so only the pages in
// use stay resident.
#include <cstddef>
#include <memory>

namespace uavtrack {

/// `bytes` of zeroed, writable memory, mapped from a file in the temporary directory
/// (TMPDIR), removed at once so nothing is left behind; anonymous memory when no file can be
/// made there (or its space reserved). Empty for 0 bytes.
std::shared_ptr<std::byte> scratch_map(std::size_t bytes);

}  // namespace uavtrack
