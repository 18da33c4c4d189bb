#pragma once
/// \file io/atomic_file.hpp
/// Outputs are written whole or not at all.

#include <string>

namespace nspg {

/// Writes `content` to `path` atomically: into a temporary file of a unique name (mkstemp) in
/// the same folder, then renamed over `path` (rename(2) is atomic within a file system). Two
/// writers racing leave one writer's file, whole; a failure removes the temporary file and
/// throws nspg::Error naming the path. `durable`: fsync the file before the rename, so that it
/// survives a machine crash too (result.json; the viewer's files, megabytes that can be made
/// again, skip it).
void writeFileAtomically(const std::string& path, const std::string& content, bool durable = true);

/// Throws nspg::Error naming `dir` unless a file can be created in it (made if missing).
void checkWritableFolder(const std::string& dir);

}  // namespace nspg
