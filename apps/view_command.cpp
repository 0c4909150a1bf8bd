#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "uavnav/core/atomic_file.h"
#include "uavnav/experiments/benchmark.h"
#include "uavnav/experiments/recording.h"
#include "uavnav/geometry/config_error.h"
#include "viewer_page.h"

namespace uavnav::apps {

void AddViewCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("view", "Replay a recording in the browser (three.js viewer)");
  cmd->footer(
      "Replay a recording of uavnav eval --record FILE or uavnav bench --record-episodes K\n"
      "(<out>/recordings/bench.json) in a 3D viewer. --out writes one self-contained HTML file\n"
      "(the viewer and the data inlined; open it by double-click, mail it); --serve PORT serves\n"
      "it on http://127.0.0.1:PORT/ instead (for recordings too big to inline; 0 picks a port).");
  struct Args {
    std::string recording, out, bundle;
    int port = -1;
    double max_inline_mb = 64.0;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("recording", a->recording, "Recording JSON file")->required();
  auto* out = cmd->add_option("--out", a->out, "Write one self-contained HTML file here");
  auto* serve = cmd->add_option("--serve", a->port, "Serve the viewer on 127.0.0.1:PORT");
  cmd->add_option("--bundle", a->bundle,
                  "The built viewer script (default: $UAVNAV_VIEWER_BUNDLE, else "
                  "viewer/uavnav_viewer.js from the working folder, else the data folder; "
                  "uavnav --help)");
  cmd->add_option("--max-inline-mb", a->max_inline_mb,
                  "Largest recording --out inlines, MB (bigger ones: use --serve)")
      ->capture_default_str();
  out->excludes(serve);
  cmd->callback([a, out, serve] {
    if (out->count() == 0 && serve->count() == 0) {
      throw geometry::ConfigError("command line", "--out", "give --out FILE.html or --serve PORT");
    }
    if (serve->count() > 0 && (a->port < 0 || a->port > 65535)) {
      throw geometry::ConfigError("command line", "--serve",
                                  "expected a port in [0, 65535], got " + std::to_string(a->port));
    }
    // Validates the whole file (format, version, array lengths) before anything is written.
    const experiments::Recording recording = experiments::LoadRecording(a->recording);
    const std::string json = experiments::ToJson(recording).dump();
    const std::string bundle = ReadTextFile(FindViewerBundle(a->bundle));
    const std::string title =
        recording.scenario.name + " (" + std::to_string(recording.episodes.size()) + " episodes)";
    if (serve->count() > 0) {
      ServeViewer(a->port, title, json, bundle);
      return;
    }
    const double mb = json.size() / 1e6;
    if (mb > a->max_inline_mb) {
      char size[96];
      std::snprintf(size, sizeof(size), "%.1f MB of data is too big to inline into one HTML "
                    "file (limit %g MB, --max-inline-mb)", mb, a->max_inline_mb);
      throw geometry::ConfigError(a->recording, "",
                                  std::string(size) + "; serve it instead: uavnav view " +
                                      a->recording + " --serve 8000");
    }
    core::WriteFileAtomically(a->out, InlineViewerHtml(title, json, bundle));
    std::fprintf(stderr, "view: wrote %s (%zu episodes, %.1f MB)\n", a->out.c_str(),
                 recording.episodes.size(), (json.size() + bundle.size()) / 1e6);
  });
}

}  // namespace uavnav::apps
