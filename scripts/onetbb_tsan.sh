# Sourced by scripts/test.sh --sanitize thread: a oneTBB built with -fsanitize=thread from
# Debian's source package of the installed libtbb12 (same version, Debian's patches), so that
# ThreadSanitizer sees the synchronisation of TBB's scheduler. Debian's libtbb12 is not
# instrumented: a task spawned on one thread and stolen by another hands its data over inside
# it, and TSan reports every such hand-off as a race.
#
#   onetbb_tsan_libdir DIR   prints DIR/prefix/lib, building it first if it is missing or of
#                            another version than the installed libtbb12
#
# The library keeps libtbb12's soname (libtbb.so.12), so LD_LIBRARY_PATH puts it under every
# library that uses TBB in the process: ours, Embree's BVH builders, OpenVDB's tree operations.
# The source comes from the deb-src twins of this machine's own apt sources, through a private
# apt state under DIR: the system's sources and lists are left as they are. About 2 MB of
# download and 25 s of build on 2 cores.

# Prints the tail of log $1 and message $2 on stderr; fails.
onetbb_tsan_fail() {
  tail -30 "$1" >&2
  echo "onetbb_tsan: $2 (log $1)" >&2
  return 1
}

onetbb_tsan_libdir() {
  # Absolute: apt reads relative Dir:: paths from /etc/apt, and the fetch runs in DIR.
  mkdir -p "$1"
  local dir
  dir="$(cd "$1" && pwd)"
  local package version
  package="$(dpkg-query -W -f='${source:Package}' libtbb12)"
  version="$(dpkg-query -W -f='${source:Version}' libtbb12)"
  local prefix="$dir/prefix"
  if [ -f "$prefix/lib/libtbb.so.12" ] && [ "$(cat "$dir/version" 2>/dev/null)" = "$version" ]; then
    echo "$prefix/lib"
    return 0
  fi
  echo "onetbb_tsan: building $package $version with -fsanitize=thread in $dir" >&2
  rm -rf "$dir"
  mkdir -p "$dir/apt/parts" "$dir/apt/lists/partial" "$dir/apt/cache/archives/partial"

  # deb-src twins of the machine's deb entries (one-line and deb822 formats).
  : >"$dir/apt/src.list"
  local f
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] && sed -n 's/^[[:space:]]*deb[[:space:]]/deb-src /p' "$f" >>"$dir/apt/src.list"
  done
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] && sed 's/^Types:.*/Types: deb-src/' "$f" >"$dir/apt/parts/$(basename "$f")"
  done
  local apt_opts=(-q -o "Dir::Etc::SourceList=$dir/apt/src.list"
    -o "Dir::Etc::SourceParts=$dir/apt/parts" -o "Dir::State::Lists=$dir/apt/lists"
    -o "Dir::Cache=$dir/apt/cache" -o "APT::Sandbox::User=$(id -un)")
  local log="$dir/apt.log"
  apt-get "${apt_opts[@]}" update >"$log" 2>&1 ||
    { onetbb_tsan_fail "$log" "apt-get update of deb-src failed"; return 1; }
  (cd "$dir" && apt-get "${apt_opts[@]}" source --download-only "$package=$version") \
    >>"$log" 2>&1 ||
    { onetbb_tsan_fail "$log" "no source package $package=$version"; return 1; }
  dpkg-source -x "$dir"/"${package}"_*.dsc "$dir/src" >>"$log" 2>&1 ||
    { onetbb_tsan_fail "$log" "dpkg-source -x failed"; return 1; }

  # TBB_SANITIZE is oneTBB's own switch (cmake/sanitize.cmake); tbbmalloc stays Debian's.
  cmake -S "$dir/src" -B "$dir/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBB_SANITIZE=thread \
    -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBBMALLOC_BUILD=OFF -DTBB_STRICT=OFF \
    -DCMAKE_INSTALL_PREFIX="$prefix" >"$dir/build.log" 2>&1 &&
    cmake --build "$dir/build" -j "$(nproc)" >>"$dir/build.log" 2>&1 &&
    cmake --install "$dir/build" >>"$dir/build.log" 2>&1 ||
    { onetbb_tsan_fail "$dir/build.log" "build failed"; return 1; }
  echo "$version" >"$dir/version"
  echo "$prefix/lib"
}
