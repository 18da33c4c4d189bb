#pragma once
// Outputs are written whole or not at all: to a hidden temporary file in the same folder,
// flushed, then renamed over the destination (rename(2) is atomic within a file system).

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "nspg/error.hpp"

namespace nspg::cli {

inline void writeFileAtomically(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(tmp.string() + ": cannot write");
    out << content;
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw Error(tmp.string() + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error(path.string() + ": cannot rename the temporary file: " + ec.message());
  }
}

}  // namespace nspg::cli
