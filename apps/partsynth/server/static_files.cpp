// Tested by tests/server/robustness_test.cpp (the viewer's files, MIME types, paths outside the
// root).
#include "server/static_files.h"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace partsynth::server {
namespace fs = std::filesystem;

// cpp-httplib (Debian's build has zlib and brotli) compresses every response whose Content-Type
// starts with "text/" or is exactly "application/javascript" / "application/json", on every
// request, at brotli's highest quality: 5 s for three.js's 1.5 MB core on this machine, against
// 0.04 s to send it. On loopback compression only costs, so the script and JSON types carry a
// charset parameter, which httplib's exact match does not compress.
std::string mime_type(const fs::path& file) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"},
      {".htm", "text/html; charset=utf-8"},
      {".js", "application/javascript; charset=utf-8"},
      {".mjs", "application/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json; charset=utf-8"},
      {".map", "application/json; charset=utf-8"},
      {".txt", "text/plain; charset=utf-8"},
      {".md", "text/plain; charset=utf-8"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".jpeg", "image/jpeg"},
      {".gif", "image/gif"},
      {".ico", "image/x-icon"},
      {".webp", "image/webp"},
      {".wasm", "application/wasm"},
      {".glb", "model/gltf-binary"},
      {".gltf", "model/gltf+json"},
      {".woff", "font/woff"},
      {".woff2", "font/woff2"},
      {".ttf", "font/ttf"},
      {".hdr", "application/octet-stream"},
      {".ktx2", "image/ktx2"},
  };
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const auto it = types.find(ext);
  return it == types.end() ? "application/octet-stream" : it->second;
}

StaticFiles::StaticFiles(fs::path web_dir, fs::path node_modules_dir)
    : roots_{{"/", std::move(web_dir)},
             {"/node_modules/three/build/", node_modules_dir / "three" / "build"},
             {"/node_modules/three/examples/jsm/",
              node_modules_dir / "three" / "examples" / "jsm"}},
      last_rescan_(std::chrono::steady_clock::now()) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const Root& r : roots_) scan(r);
}

void StaticFiles::scan(const Root& root) {
  std::error_code ec;
  if (!fs::is_directory(root.dir, ec) || fs::is_symlink(root.dir, ec)) return;
  // The default options do not follow directory symlinks; file symlinks are skipped below.
  for (fs::recursive_directory_iterator it(root.dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path rel = it->path().lexically_relative(root.dir);
    const bool hidden = std::any_of(rel.begin(), rel.end(),
                                    [](const fs::path& part) { return part.string()[0] == '.'; });
    if (hidden || it->is_symlink(ec)) {
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file(ec)) files_[root.url_prefix + rel.generic_string()] = it->path();
  }
}

std::optional<StaticFile> StaticFiles::find(const std::string& url_path) {
  const std::string key = url_path == "/" ? "/index.html" : url_path;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = files_.find(key);
  const auto now = std::chrono::steady_clock::now();
  if (it == files_.end() && now - last_rescan_ > std::chrono::seconds(1)) {
    last_rescan_ = now;
    std::erase_if(files_, [&](const auto& kv) { return kv.first.rfind("/node_modules/", 0) != 0; });
    scan(roots_.front());
    it = files_.find(key);
  }
  if (it == files_.end()) return std::nullopt;
  return StaticFile{it->second, mime_type(it->second)};
}

size_t StaticFiles::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return files_.size();
}

}  // namespace partsynth::server
