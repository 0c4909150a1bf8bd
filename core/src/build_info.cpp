#include "uavnav/core/build_info.h"

// UAVNAV_VERSION, UAVNAV_GIT_COMMIT, UAVNAV_BUILD_TYPE, UAVNAV_NATIVE_BUILD: written by
// cmake/uavnav_build_info.cmake on every build (rewritten only when the commit changes).
#include "uavnav_build_info.h"

namespace uavnav::core {
namespace {

std::string Compiler() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("GCC ") + __VERSION__;
#else
  return "unknown compiler";
#endif
}

// The vector extensions this translation unit is compiled for: the modules share their
// architecture flags (cmake/uavnav_helpers.cmake), so these are the library's.
std::string Simd() {
  std::string s = UAVNAV_NATIVE_BUILD ? "-march=native:" : "portable:";
#ifdef __AVX512F__
  s += " avx512f";
#endif
#ifdef __AVX2__
  s += " avx2";
#endif
#ifdef __FMA__
  s += " fma";
#endif
#if defined(__AVX__) && !defined(__AVX2__)
  s += " avx";
#endif
#if defined(__SSE4_2__) && !defined(__AVX__)
  s += " sse4.2";
#endif
#if defined(__SSE2__) && !defined(__SSE4_2__)
  s += " sse2";
#endif
#ifdef __ARM_NEON
  s += " neon";
#endif
  return s;
}

}  // namespace

const BuildInfo& GetBuildInfo() {
  static const BuildInfo info{UAVNAV_VERSION, UAVNAV_GIT_COMMIT, UAVNAV_BUILD_TYPE, Compiler(),
                              Simd()};
  return info;
}

const std::string& VersionString() {
  static const std::string text = [] {
    const BuildInfo& b = GetBuildInfo();
    return "uavnav " + b.version + " (commit " + b.commit + ", " + b.build_type + ", " +
           b.compiler + ", " + b.simd + ")";
  }();
  return text;
}

}  // namespace uavnav::core
