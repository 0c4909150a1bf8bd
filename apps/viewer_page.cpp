#include "viewer_page.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#ifdef UAVNAV_HAVE_HTTPLIB
#include <httplib.h>
#endif

#include "uavnav/core/config_error.h"
#include "uavnav/core/data_files.h"

namespace uavnav::apps {
namespace {

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string Head(const std::string& title) {
  return "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<link rel=\"icon\" href=\"data:,\">\n"
         "<title>uavnav viewer: " + Escape(title) + "</title>\n</head>\n<body>\n";
}

}  // namespace

std::string FindViewerBundle(const std::string& flag) {
  const std::string how = "scripts/setup builds it when node and npm are installed";
  std::string path = flag;
  std::string from = "--bundle";
  if (path.empty()) {
    const char* env = std::getenv("UAVNAV_VIEWER_BUNDLE");
    if (env && *env) {
      path = env;
      from = "UAVNAV_VIEWER_BUNDLE";
    }
  }
  if (path.empty()) {
    // The default bundle: a default file of the data folder (the build's or the installed one).
    try {
      return core::FindDataFile(kViewerBundleFile);
    } catch (const core::ConfigError& e) {
      throw std::runtime_error("the viewer is not built: no bundle " +
                               std::string(kViewerBundleFile) + ": " + e.detail() + "; " + how);
    }
  }
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("the viewer is not built: no bundle at " + path + " (from " + from +
                             "); " + how);
  }
  return path;
}

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string InlineViewerHtml(const std::string& title, const std::string& recording_json,
                             const std::string& bundle_js) {
  std::string lower = bundle_js;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.find("</script") != std::string::npos) {
    throw std::runtime_error("the viewer bundle contains '</script' and cannot be inlined");
  }
  // In JSON, "</" can only occur inside strings, where "<\/" means the same.
  std::string data;
  data.reserve(recording_json.size() + 16);
  for (size_t k = 0; k < recording_json.size(); ++k) {
    data += recording_json[k];
    if (recording_json[k] == '<' && k + 1 < recording_json.size() && recording_json[k + 1] == '/') {
      data += '\\';
    }
  }
  return Head(title) + "<script>window.UAVNAV_RECORDING = " + data + ";</script>\n<script>\n" +
         bundle_js + "\n</script>\n</body>\n</html>\n";
}

std::string ServedViewerHtml(const std::string& title) {
  return Head(title) + "<script src=\"uavnav_viewer.js\"></script>\n</body>\n</html>\n";
}

void ServeViewer(int port, const std::string& title, const std::string& recording_json,
                 const std::string& bundle_js) {
#ifdef UAVNAV_HAVE_HTTPLIB
  httplib::Server server;
  const std::string page = ServedViewerHtml(title);
  server.Get("/", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(page, "text/html; charset=utf-8");
  });
  server.Get("/uavnav_viewer.js", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(bundle_js, "text/javascript; charset=utf-8");
  });
  server.Get("/recording.json", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(recording_json, "application/json");
  });
  const std::string host = "127.0.0.1";
  int bound = port;
  if (port == 0) {
    bound = server.bind_to_any_port(host);
  } else if (!server.bind_to_port(host, port)) {
    bound = -1;
  }
  if (bound <= 0) {
    throw std::runtime_error("cannot listen on " + host + ":" + std::to_string(port) +
                             " (in use? try another --serve port)");
  }
  std::printf("uavnav view: serving http://%s:%d/ (Ctrl-C to stop)\n", host.c_str(), bound);
  std::fflush(stdout);
  server.listen_after_bind();
#else
  (void)port, (void)title, (void)recording_json, (void)bundle_js;
  throw std::runtime_error("this build has no HTTP server (install libcpp-httplib-dev and "
                           "rebuild); use --out viewer.html instead");
#endif
}

}  // namespace uavnav::apps
