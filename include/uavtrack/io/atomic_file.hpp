#pragma once
// Outputs appear whole or not at all: everything is written to a temporary sibling, synced to the
// disk and renamed into place, then the directory is synced, so neither an interrupted run nor
// a power loss leaves a half-written file behind.
//
// Temporaries are created exclusively under unpredictable names (mkstemp / mkdtemp style:
// O_CREAT | O_EXCL | O_NOFOLLOW, never an existing file, link or directory), so a link planted
// beside an output cannot redirect the write. The first write into a directory removes the
// temporaries left there by processes no longer alive (a writer killed with SIGKILL).
// A write that fails says why: every error names the OS error (std::system_error).
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace uavtrack {

/// Calls `fill` with a stream on a new temporary file beside `path`, then renames it to `path`.
/// On any exception (or a stream failure) the temporary is removed and the error propagates.
/// A `path` naming a directory ("out/", or an existing one) is a UsageError: a file is expected.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& fill);

void write_text_atomically(const std::filesystem::path& path, std::string_view text);

/// "rec/" -> "rec" (and "rec//" -> "rec"): the directory either spelling means.
std::filesystem::path without_trailing_slash(const std::filesystem::path& path);

/// A fresh, unpredictable temporary sibling name for `path` ("<name>.partial-<pid>-<16 hex
/// digits>"); nothing is created.
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

/// A new empty directory beside `target` (created exclusively under a temporary_sibling name;
/// an existing directory or link there is never used), to be filled and then passed to
/// replace_directory. Creates `target`'s parent directories.
std::filesystem::path create_staging_directory(const std::filesystem::path& target);

/// Replaces directory `target` by the fully written directory `staged`: every file in `staged`
/// is synced, then the two are swapped in one step (renameat2 RENAME_EXCHANGE), so `target`
/// always exists, and the old content is removed. Where the filesystem cannot exchange, the
/// old target is moved aside just before the rename (a moment without it).
void replace_directory(const std::filesystem::path& staged, const std::filesystem::path& target);

/// Removes the temporaries ("<name>.partial-<pid>-<hex>") in `dir` whose process is no longer
/// alive on this machine; a live process's, this one's and any other name are left alone.
void remove_stale_partials(const std::filesystem::path& dir);

}  // namespace uavtrack
