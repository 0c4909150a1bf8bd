#pragma once
/** @file The replay viewer's page: one self-contained HTML file, or served on 127.0.0.1. */

#include <string>

namespace uavnav::apps {

/** The viewer bundle as a default file (core::FindDataFile): <data folder>/viewer/... */
inline constexpr const char* kViewerBundleFile = "viewer/uavnav_viewer.js";

/**
 * Where the built viewer bundle (viewer/ → build/viewer/uavnav_viewer.js) is: `flag` when not
 * empty, else $UAVNAV_VIEWER_BUNDLE, else kViewerBundleFile in the data folder (installed:
 * <prefix>/share/uavnav/viewer; in a build tree <build>/share/uavnav/viewer → <build>/viewer).
 * @throws std::runtime_error naming the path(s) and how to build it when the file does not exist.
 */
std::string FindViewerBundle(const std::string& flag);

/** Reads a whole file. @throws std::runtime_error when it cannot be read. */
std::string ReadTextFile(const std::string& path);

/**
 * The self-contained page: the recording JSON and the bundle inlined as classic scripts (no
 * module scripts, no fetch), so that it opens from file://. `recording_json` is escaped so that
 * it cannot end its script element.
 * @throws std::runtime_error when the bundle itself contains "</script".
 */
std::string InlineViewerHtml(const std::string& title, const std::string& recording_json,
                             const std::string& bundle_js);

/**
 * The served page: loads uavnav_viewer.js and fetches recording.json from the same origin.
 */
std::string ServedViewerHtml(const std::string& title);

/**
 * Serves "/" (ServedViewerHtml), "/uavnav_viewer.js" and "/recording.json" on 127.0.0.1:port
 * until the process is stopped; port 0 picks a free port. Prints the address on stdout first.
 * @throws std::runtime_error when the port cannot be bound (or the build has no HTTP server).
 */
void ServeViewer(int port, const std::string& title, const std::string& recording_json,
                 const std::string& bundle_js);

}  // namespace uavnav::apps
