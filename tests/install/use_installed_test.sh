#!/usr/bin/env bash
# uavnav installed and used as a user does (issue 31): from an empty folder, with the source
# and build trees out of reach (tmpfs mounted over them in a private mount namespace), every
# command with its defaults: --version, scene, clearance, plan, eval of a baseline and of the
# shipped navigator (--model), a small bench, view --out, and `import uavnav` in Python; then
# that typed paths are not reinterpreted and that --data-dir / UAVNAV_DATA_DIR override the
# installed data folder. The navigator's per-episode rows must equal, byte for byte, those of
# the same command run in the source tree with the build tree's binary.
#
#   prefix  cmake --install into a temporary prefix (PATH and PYTHONPATH point there).
#   deb     the Debian packages of this build (cpack), installed with `apt-get install
#           ./uavnav_*.deb ./uavnav-dev_*.deb` into the machine as this namespace sees it:
#           /usr, /etc and /var are overlays that vanish with the namespace, so the machine
#           itself is left as it was. Then also `find_package(uavnav)` from a consumer project
#           with no CMAKE_PREFIX_PATH. Needs root, apt-get and overlayfs, else exit 77 (skipped).
# Without a mount namespace (root, or unprivileged user namespaces) the trees cannot be hidden:
# exit 77.
#
# Usage: use_installed_test.sh prefix|deb BINARY_DIR SOURCE_DIR [PYTHON_INSTALL_DIR]
# (PYTHON_INSTALL_DIR: the module's folder under the prefix; empty when the build has none.)
# UAVNAV_INSTALL_TEST_EPISODES: navigator episodes compared (default 40).
set -euo pipefail
mode="$1"
binary_dir="$(cd "$2" && pwd -P)"
source_dir="$(cd "$3" && pwd -P)"
python_dir="${4:-}"
episodes="${UAVNAV_INSTALL_TEST_EPISODES:-40}"
case "$mode" in prefix | deb) ;; *) echo "usage: $0 prefix|deb BINARY_DIR SOURCE_DIR PYTHON_DIR" >&2; exit 2 ;; esac

skip() { echo "skipped: $*"; exit 77; }
command -v unshare > /dev/null || skip "unshare (util-linux) is missing"
if [ "$(id -u)" -eq 0 ]; then
  namespace=(unshare --mount --propagation private)
elif [ "$mode" = prefix ] && unshare --user --map-root-user --mount true 2> /dev/null; then
  namespace=(unshare --user --map-root-user --mount --propagation private)
else
  skip "no private mount namespace to hide the source and build trees in (needs root)"
fi
if [ "$mode" = deb ]; then
  [ "$(id -u)" -eq 0 ] || skip "installing the .deb needs root"
  command -v apt-get > /dev/null && command -v dpkg-deb > /dev/null || skip "not a Debian system"
  grep -qw overlay /proc/filesystems || modprobe overlay 2> /dev/null || skip "no overlayfs"
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/uavnav_installed.XXXXXX")"
trap 'rm -rf "$work"' EXIT
case "$work/" in "$source_dir"/* | "$binary_dir"/*) echo "the temporary folder $work is inside a tree to hide" >&2; exit 1 ;; esac

# The reference: the same commands in the source tree, with the build tree's binary: the
# shipped navigator on the default scenario, and hybrid_sac there (its outcomes vary: a row
# that moved would show).
navigator=(eval --model navigator_sac --episodes "$episodes" --threads 2 --quiet --json)
(cd "$source_dir" && "$binary_dir/apps/uavnav" "${navigator[@]}" \
   --episodes-csv "$work/source_episodes.csv" > "$work/source_eval.json")
hybrid=(eval --model hybrid_sac --episodes 100 --threads 2 --quiet --no-reference --json)
(cd "$source_dir" && "$binary_dir/apps/uavnav" "${hybrid[@]}" \
   --episodes-csv "$work/source_hybrid.csv" > "$work/source_hybrid.json")
"$binary_dir/apps/uavnav" --version > "$work/build_version.txt"

if [ "$mode" = prefix ]; then
  cmake --install "$binary_dir" --prefix "$work/prefix" > "$work/install.log"
  bin_dir="$work/prefix/bin"
  data_dir="$work/prefix/share/uavnav"
  python_path="$work/prefix/$python_dir"
else
  (cd "$binary_dir" && cpack --config CPackConfig.cmake -B "$work/packages") > "$work/cpack.log" ||
    { cat "$work/cpack.log"; exit 1; }
  ls "$work"/packages/uavnav_*.deb "$work"/packages/uavnav-dev_*.deb > /dev/null
  cp -r "$source_dir/tests/install/consumer" "$work/consumer"
  bin_dir=/usr/bin
  data_dir=/usr/share/uavnav
  python_path=""
fi

cat > "$work/as_a_user.sh" << 'SCRIPT'
set -euo pipefail
mode="$1" work="$2" source_dir="$3" binary_dir="$4" bin_dir="$5" data_dir="$6" python_path="$7"
python_dir_given="$8"
shift 8
navigator=("$@")
fail() { echo "FAILED: $*" >&2; exit 1; }
# Runs a command, keeping its stdout in $work/out and its stderr in $work/err.
run() {
  if ! "$@" > "$work/out" 2> "$work/err"; then
    echo "--- stdout"; cat "$work/out"; echo "--- stderr"; cat "$work/err"
    fail "$*"
  fi
}
json() { python3 -c "import json, sys; d = json.load(open('$work/out')); print($1)"; }

# Out of reach: a tmpfs over each tree (the build tree first: it may lie inside the source).
mount -t tmpfs -o size=1m uavnav-hidden-build "$binary_dir"
mount -t tmpfs -o size=1m uavnav-hidden-source "$source_dir"
[ ! -e "$source_dir/configs" ] && [ ! -e "$binary_dir/CMakeCache.txt" ] || fail "a tree is still visible"

if [ "$mode" = deb ]; then
  # The machine as this namespace sees it: changes to /usr, /etc and /var stay in $work.
  for d in usr etc var; do
    mkdir -p "$work/overlay/$d.upper" "$work/overlay/$d.work"
    mount -t overlay "uavnav-test-$d" \
      -o "lowerdir=/$d,upperdir=$work/overlay/$d.upper,workdir=$work/overlay/$d.work" "/$d"
  done
  [ ! -e /usr/bin/uavnav ] || fail "uavnav is already installed in /usr/bin: the test would not show the package's"
  # What the packages depend on is on a build machine already (installed, or in apt's cache)
  # or fetched by apt, as on a fresh Debian 12. (apt-get --no-download refuses local .deb files:
  # "Internal Error, Pathname to install is not absolute".)
  DEBIAN_FRONTEND=noninteractive run apt-get install -y -q --no-install-recommends \
    "$work"/packages/uavnav_*.deb "$work"/packages/uavnav-dev_*.deb
  echo "apt installed:" $(awk '/^The following NEW/ {on = 1; next} on && /^  / {print; next} {on = 0}' "$work/out")
  run dpkg-query -W -f '${Depends}' uavnav
  echo "uavnav Depends: $(cat "$work/out")"
  run dpkg-query -W -f '${Depends}' uavnav-dev
  echo "uavnav-dev Depends: $(cat "$work/out")"
fi

empty="$work/empty"
mkdir "$empty"
cd "$empty"
unset UAVNAV_DATA_DIR UAVNAV_VIEWER_BUNDLE PYTHONPATH
export PATH="$bin_dir:/usr/bin:/bin"
[ "$(command -v uavnav)" = "$bin_dir/uavnav" ] || fail "uavnav is not $bin_dir/uavnav"

run uavnav --version
[ "$(cat "$work/out")" = "$(cat "$work/build_version.txt")" ] ||
  fail "--version: '$(cat "$work/out")', the build says '$(cat "$work/build_version.txt")'"
grep -q '^uavnav [0-9.]* (commit [0-9a-f]' "$work/out" || fail "--version names no commit"
run uavnav --help
grep -q "Data folder now: $data_dir" "$work/out" || fail "--help does not name the data folder $data_dir"

run uavnav scene --json
[ "$(json "d['name']")" = paper_test ] || fail "scene: not the default paper_test"
run uavnav clearance --time 0 --point 30,30,7.5 --json
run uavnav plan --json
[ "$(json "len(d['waypoints']) >= 2")" = True ] || fail "plan: no path"
run uavnav eval --controller potential_field --episodes 4 --threads 2 --quiet --json
[ "$(json "d['metrics']['episodes']")" = 4 ] || fail "eval of a baseline"

# The shipped navigator: the same rows (outcome, return, path, clearance, final position) as in
# the source tree.
outcomes() { cut -d, -f3 "$1" | tail -n +2 | sort | uniq -c | tr -s ' \n' ' '; }
run uavnav "${navigator[@]}" --episodes-csv "$work/installed_episodes.csv"
cmp "$work/source_episodes.csv" "$work/installed_episodes.csv" ||
  fail "the navigator's episodes differ from the source tree's"
run uavnav eval --model hybrid_sac --episodes 100 --threads 2 --quiet --no-reference --json \
  --episodes-csv "$work/installed_hybrid.csv"
cmp "$work/source_hybrid.csv" "$work/installed_hybrid.csv" ||
  fail "hybrid_sac's episodes differ from the source tree's"
echo "the same rows as in the source tree: navigator_sac $(outcomes "$work/installed_episodes.csv")," \
  "hybrid_sac $(outcomes "$work/installed_hybrid.csv")"

# A small bench of the default config: every shipped model found (nothing skipped).
run uavnav bench --episodes 1 --threads 2 --quiet --record-episodes 1 --out bench
run cat bench/summary.json
[ "$(json "d['uavnav_version']")" = "$(cat "$work/build_version.txt")" ] || fail "summary.json: uavnav_version"
[ "$(json "len(d['skipped'])")" = 0 ] || fail "bench skipped methods: $(json "d['skipped']")"
echo "bench: $(json "len(d['methods'])") methods"
run uavnav view bench/recordings/bench.json --out viewer.html
grep -q 'window.UAVNAV_RECORDING' viewer.html || fail "view: no recording inlined"
[ "$(stat -c %s viewer.html)" -gt "$(stat -c %s "$data_dir/viewer/uavnav_viewer.js")" ] ||
  fail "view: the bundle is not inlined"

# Python, from the installed module, with its defaults.
if [ "$python_dir_given" = yes ]; then
  PYTHONPATH="$python_path" run python3 - "$data_dir" "$(cat "$work/build_version.txt")" << 'PY'
import os, sys
import uavnav
data_dir, version = sys.argv[1], sys.argv[2]
assert os.path.realpath(uavnav.data_dir()) == os.path.realpath(data_dir), uavnav.data_dir()
assert uavnav.version() == version, uavnav.version()
env = uavnav.UavNavEnv()
obs, info = env.reset(seed=1000000)
assert env.scenario.name == "paper_train", env.scenario.name
result = uavnav.evaluate(checkpoint=uavnav.model_path("navigator_sac"), episodes=2, threads=1,
                         reference=False)
assert result["metrics"]["episodes"] == 2
print(uavnav.__file__)
PY
  case "$(cat "$work/out")" in
    "${python_path:-/usr/lib/}"*) echo "python: import uavnav from $(cat "$work/out")" ;;
    *) fail "python imported uavnav from $(cat "$work/out")" ;;
  esac
else
  echo "python: the build has no Python module (skipped)"
fi

# Typed paths are read as given: the source tree's relative path does not resolve here.
if uavnav eval --controller straight --scenario configs/scenarios/paper_test.yaml --episodes 1 \
     > "$work/out" 2> "$work/err"; then
  fail "a typed relative path was looked up in the data folder"
fi
grep -q 'configs/scenarios/paper_test.yaml: cannot read file' "$work/err" || fail "$(cat "$work/err")"

# --data-dir and UAVNAV_DATA_DIR override the installed folder.
mkdir -p mine/configs/scenarios
cp "$data_dir/configs/scenarios/empty.yaml" mine/configs/scenarios/paper_test.yaml
run uavnav --data-dir mine scene --json
[ "$(json "d['name']")" = empty ] || fail "--data-dir: not its scenario"
UAVNAV_DATA_DIR="$empty/mine" run uavnav scene --json
[ "$(json "d['name']")" = empty ] || fail "UAVNAV_DATA_DIR: not its scenario"
if UAVNAV_DATA_DIR="$empty/nowhere" uavnav scene > "$work/out" 2> "$work/err"; then
  fail "a missing UAVNAV_DATA_DIR folder was not refused"
fi
grep -q "nor in the data folder $empty/nowhere (UAVNAV_DATA_DIR)" "$work/err" || fail "$(cat "$work/err")"

if [ "$mode" = deb ]; then
  # The dev package: a consumer project finds the package with no CMAKE_PREFIX_PATH.
  run cmake -S "$work/consumer" -B "$work/consumer-build" -DCMAKE_BUILD_TYPE=Release
  run cmake --build "$work/consumer-build"
  run "$work/consumer-build/consumer" "$data_dir/configs/scenarios/paper_test.yaml"
  echo "consumer: built against /usr and ran"
fi
echo "all commands worked from an empty folder with only the installed files ($mode)"
SCRIPT

python_dir_given=no
[ -n "$python_dir" ] && python_dir_given=yes
"${namespace[@]}" bash "$work/as_a_user.sh" "$mode" "$work" "$source_dir" "$binary_dir" \
  "$bin_dir" "$data_dir" "$python_path" "$python_dir_given" "${navigator[@]}"
