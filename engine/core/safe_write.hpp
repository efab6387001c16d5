#pragma once
// Writing a file so that nobody ever sees half of it, and nothing is left behind.
#include <filesystem>
#include <string>
#include <string_view>

namespace visaccess {

// Replaces `target` with `data` atomically: the bytes go to a new temporary file beside it
// (".NAME.XXXXXX.tmp", created with O_EXCL | O_NOFOLLOW, so a file or a symlink planted
// under a guessable name is never written through), are fsync'ed, and the temporary is
// renamed over the target; the folder is fsync'ed after the rename. The temporary is removed
// on every failure, and SIGINT, SIGTERM and SIGHUP are held back from the creation of the
// temporary to its rename or removal, so an interrupted write leaves the old file and no
// temporary (only SIGKILL or a power cut can leave one, matched by .gitignore's ".*.tmp").
// Missing parent folders are created. A target symlink is replaced by the file (rename
// semantics), not followed.
//
// Throws UsageError (exit 2) when the target cannot be a file at all (it is a folder, a
// parent is not a folder, no permission, a read-only file system, a name too long) and
// std::runtime_error (exit 1) when writing fails midway (a full disk, an I/O error).
void write_file_atomically(const std::filesystem::path& target, std::string_view data);

// `name` made a safe single file name: every character other than ASCII letters, digits,
// '-', '_' and '.' becomes '_', a name that would be "", "." or ".." (or start with '.',
// hidden) gets a leading '_', and it is cut to 100 characters. Used where a user's text (a
// scene's `name:`) becomes part of a path, so it can never climb out of its folder.
std::string safe_file_name(std::string_view name);

}  // namespace visaccess
