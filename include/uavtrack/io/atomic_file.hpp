#pragma once
// Outputs appear whole or not at all: everything is written to a temporary sibling, synced to the
// disk and renamed into place, then the directory is synced, so neither an interrupted run nor
// a power loss leaves a half-written file behind.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace uavtrack {

/// Calls `fill` with a stream on a temporary file beside `path`, then renames it to `path`.
/// On any exception (or a stream failure) the temporary is removed and the error propagates.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& fill);

void write_text_atomically(const std::filesystem::path& path, std::string_view text);

/// A unique temporary sibling name for `path` ("<name>.partial-<pid>-<n>").
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

/// Replaces directory `target` by the fully written directory `staged`: every file in `staged`
/// is synced, then the two are swapped in one step (renameat2 RENAME_EXCHANGE), so `target`
/// always exists, and the old content is removed. Where the filesystem cannot exchange, the
/// old target is moved aside just before the rename (a moment without it).
void replace_directory(const std::filesystem::path& staged, const std::filesystem::path& target);

}  // namespace uavtrack
