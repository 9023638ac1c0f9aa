#!/usr/bin/env bash
# Builds an OpenMP + Serial Kokkos (and optionally Teuchos/KokkosKernels/Tpetra) from Debian's own
# trilinos source package, at exactly the version of the installed libtrilinos-kokkos-dev, because
# Debian 12 ships Kokkos with the Serial backend only. Installs outside the source tree and reuses
# an install whose stamp (source version + configure options + compiler) matches.
#
# Usage: scripts/build-openmp-kokkos.sh [--with-tpetra] [--jobs N] [--help]
#   --with-tpetra  also build Teuchos + KokkosKernels + Tpetra (Kokkos OpenMP+Serial, MPI,
#                  ETI double/int/long long on the Serial and OpenMP nodes); slow: ~1 h on 2 cores
#   --jobs N       parallel build jobs (default: $FRACAS_DEPS_JOBS or nproc)
# Environment:
#   FRACAS_DEPS_DIR  cache for sources, builds and installs
#                    (default ${XDG_CACHE_HOME:-$HOME/.cache}/fracas)
# Output: the last lines are FRACAS_KOKKOS_OPENMP_PREFIX=<path> (and, with --with-tpetra,
#   FRACAS_TRILINOS_OPENMP_PREFIX=<path>), for callers to parse. Run under `nice -n 19` to keep a
#   machine responsive; nice is inherited by every compile.
set -euo pipefail

log() { echo "[build-openmp-kokkos] $*"; }
die() { echo "[build-openmp-kokkos] error: $*" >&2; exit 1; }

with_tpetra=0
jobs=${FRACAS_DEPS_JOBS:-$(nproc)}
while [ $# -gt 0 ]; do
  case "$1" in
    --with-tpetra) with_tpetra=1 ;;
    --jobs) [ $# -ge 2 ] || die "--jobs needs a value"; jobs=$2; shift ;;
    --jobs=*) jobs=${1#--jobs=} ;;
    -h|--help) sed -n '2,/^set -euo/{/^set -euo/d;s/^# \{0,1\}//;p}' "$0"; exit 0 ;;
    *) die "unknown argument: $1 (see --help)" ;;
  esac
  shift
done

deps_dir=${FRACAS_DEPS_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/fracas}
mkdir -p "$deps_dir"
deps_dir=$(cd "$deps_dir" && pwd)

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive

# Wall-clock timing per stage.
since() { awk -v a="$1" -v b="$EPOCHREALTIME" 'BEGIN{printf "%.1f", b-a}'; }
stage_start() { stage_name=$1; stage_t0=$EPOCHREALTIME; log "== $stage_name"; }
stage_end() { log "== $stage_name: $(since "$stage_t0") s"; }

# The source must match the installed binary package exactly (same Kokkos sources, same patches).
deb_version=$(dpkg-query -W -f='${Version}' libtrilinos-kokkos-dev 2>/dev/null) \
  || die "libtrilinos-kokkos-dev is not installed (run scripts/install-deps.sh)"
upstream_version=${deb_version#*:}; upstream_version=${upstream_version%-*}   # 13.2.0
trilinos_series=$(echo "$upstream_version" | cut -d. -f1,2)                   # 13.2
# Kokkos version from Debian's header (KOKKOS_VERSION 30401 -> 3.4.1); checked against the source later.
kokkos_header=/usr/include/trilinos/KokkosCore_config.h
kv=$(sed -n 's/^#define KOKKOS_VERSION \([0-9]*\).*/\1/p' "$kokkos_header" 2>/dev/null || true)
[ -n "$kv" ] || die "cannot read KOKKOS_VERSION from $kokkos_header"
kokkos_version="$((kv / 10000)).$((kv / 100 % 100)).$((kv % 100))"

src_dir=$deps_dir/src/trilinos-$deb_version         # partial, Debian-patched source tree
dl_dir=$deps_dir/src/debian-$deb_version            # .dsc, orig and debian tarballs from apt
kokkos_build=$deps_dir/build/kokkos-$kokkos_version-openmp
kokkos_prefix=$deps_dir/kokkos-$kokkos_version-openmp
tri_build=$deps_dir/build/trilinos-$trilinos_series-openmp
tri_prefix=$deps_dir/trilinos-$trilinos_series-openmp
compiler_id=$(c++ --version | head -n1)

# --- Source: deb-src entry, apt-get source --download-only, partial unpack + Debian patches -----------

ensure_deb_src() {
  local codename f=/etc/apt/sources.list.d/fracas-deb-src.sources want
  codename=$(. /etc/os-release && echo "${VERSION_CODENAME:?}")
  # Same archive as the binary packages (deb.debian.org, see /etc/apt/sources.list.d/debian.sources).
  want="# Added by Fracas scripts/build-openmp-kokkos.sh: source packages for apt-get source.
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: $codename $codename-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg"
  local t0=$EPOCHREALTIME
  if [ "$(cat "$f" 2>/dev/null)" != "$want" ]; then
    log "adding $f"
    printf '%s\n' "$want" | $SUDO tee "$f" > /dev/null
    $SUDO apt-get update -qq
    log "apt-get update: $(since "$t0") s"
  elif ! apt-cache showsrc trilinos 2>/dev/null | grep -x "Version: $deb_version" > /dev/null; then
    $SUDO apt-get update -qq   # entry present but its source index not downloaded yet
    log "apt-get update: $(since "$t0") s"
  fi
  if ! dpkg-query -W -f='${Status}' dpkg-dev 2>/dev/null | grep -q "install ok installed"; then
    $SUDO apt-get install -y -qq --no-install-recommends dpkg-dev   # apt-get source needs it
  fi
}

# Downloads (checksum-verified by apt) the .dsc and tarballs of exactly $deb_version, once.
fetch_source() {
  local dsc=$dl_dir/trilinos_${deb_version#*:}.dsc
  [ -f "$dl_dir/.complete" ] && return 0
  ensure_deb_src
  mkdir -p "$dl_dir"
  local t0=$EPOCHREALTIME
  (cd "$dl_dir" && apt-get source --download-only -qq "trilinos=$deb_version")
  [ -f "$dsc" ] || die "apt-get source did not produce $dsc"
  log "downloaded $(du -sh "$dl_dir" | cut -f1) in $(since "$t0") s"
  touch "$dl_dir/.complete"
}

# Patch files listed in debian/patches/series, in order (comments and blank lines dropped).
series_patches() {
  sed -e 's/#.*//' -e 's/[[:space:]].*//' -e '/^$/d' "$src_dir/debian/patches/series" \
    | sed "s#^#$src_dir/debian/patches/#"
}
# Files a quilt patch (-p1) changes or creates.
patch_files() { awk '/^\+\+\+ /{p=$2; sub(/^[^\/]*\//, "", p); print p}' "$1"; }
# The part of patch $1 that changes file $2 (text between file sections is ignored by patch).
patch_section() {
  awk -v want="$2" '
    /^--- / { if ((getline nxt) > 0 && nxt ~ /^\+\+\+ /) {
                p = nxt; sub(/^\+\+\+ [^\/]*\//, "", p); sub(/[ \t].*/, "", p); on = (p == want) }
              if (on) { print; print nxt }; next }
    on' "$1"
}
# True if file $1 lies under a path already unpacked into $src_dir.
is_extracted() {
  local m
  while read -r m; do case "$1" in "$m"|"$m"/*) return 0 ;; esac; done < "$src_dir/.fracas-paths"
  return 1
}

# Unpacks only the listed paths of the orig tarball into $src_dir (the whole tree is 55k files), then
# applies, in series order like dpkg-source, the parts of Debian's patches that touch unpacked files.
# Files of packages we do not unpack are not created: TriBITS treats any packages/<dir> as present.
# State: .fracas-paths (unpacked paths) and .fracas-patched (patch:file already applied).
extract_paths() {
  local orig debtar top p missing=() pf f n=0 t0
  fetch_source
  t0=$EPOCHREALTIME
  orig=$(echo "$dl_dir"/trilinos_"$upstream_version".orig.tar.*)          # .gz for 13.2.0
  debtar=$(echo "$dl_dir"/trilinos_"${deb_version#*:}".debian.tar.*)
  [ -f "$orig" ] || die "no orig tarball in $dl_dir (remove the directory to refetch)"
  [ -f "$debtar" ] || die "no debian tarball in $dl_dir (remove the directory to refetch)"
  mkdir -p "$src_dir"
  touch "$src_dir/.fracas-paths" "$src_dir/.fracas-patched"
  for p in "$@"; do grep -qxF "$p" "$src_dir/.fracas-paths" || missing+=("$p"); done
  [ ${#missing[@]} -eq 0 ] && return 0
  [ -f "$src_dir/debian/patches/series" ] || tar -xf "$debtar" -C "$src_dir"
  top=$({ tar -tf "$orig" || true; } | head -n1); top=${top%%/*}
  log "extracting ${missing[*]} from $(basename "$orig")"
  tar -xf "$orig" -C "$src_dir" --strip-components=1 "${missing[@]/#/$top/}"
  # Freshly unpacked files are unpatched again, whatever an interrupted earlier run recorded.
  for p in "${missing[@]}"; do
    awk -F: -v m="$p" '{f = substr($0, index($0, ":") + 1)} !(f == m || index(f, m "/") == 1)' \
      "$src_dir/.fracas-patched" > "$src_dir/.fracas-patched.tmp"
    mv "$src_dir/.fracas-patched.tmp" "$src_dir/.fracas-patched"
  done
  printf '%s\n' "${missing[@]}" >> "$src_dir/.fracas-paths"
  while read -r pf; do
    for f in $(patch_files "$pf"); do
      is_extracted "$f" || continue
      grep -qxF "$(basename "$pf"):$f" "$src_dir/.fracas-patched" && continue
      patch_section "$pf" "$f" | patch -d "$src_dir" -s -t -F 0 -N -p1 --no-backup-if-mismatch \
        || die "Debian patch $(basename "$pf") failed on $f"
      echo "$(basename "$pf"):$f" >> "$src_dir/.fracas-patched"
      n=$((n + 1))
    done
  done < <(series_patches)
  log "extracted, applied $n file changes from debian/patches in $(since "$t0") s"
}

# --- Build helper: configure (once per option set), build, install, write stamp ---------------------

# What an install was built from; an install is reused only if its stamp equals this exactly.
stamp_text() { printf '%s\n' "source=trilinos $deb_version" "compiler=$compiler_id" "$@"; }
is_current() {
  local prefix=$1; shift
  [ "$(cat "$prefix/.fracas-stamp" 2>/dev/null)" = "$(stamp_text "$@")" ]
}

# build_stage NAME SRC BUILD PREFIX cmake-args...
build_stage() {
  local name=$1 src=$2 build=$3 prefix=$4; shift 4
  local stamp=$prefix/.fracas-stamp want
  want=$(stamp_text "$@")
  if is_current "$prefix" "$@"; then
    log "reusing $name in $prefix (stamp matches)"
    return 0
  fi
  stage_start "$name: configure"
  mkdir -p "$build"
  # Reconfigure from a clean cache when options changed; object files are kept for reuse.
  if [ -f "$build/.fracas-options" ] && [ "$(cat "$build/.fracas-options")" != "$want" ]; then
    rm -f "$build/CMakeCache.txt"
  fi
  local clog=$build/fracas-configure.log blog=$build/fracas-build.log
  cmake -S "$src" -B "$build" -G "Unix Makefiles" -DCMAKE_INSTALL_PREFIX="$prefix" "$@" > "$clog" 2>&1 \
    || { tail -n 60 "$clog"; die "$name: configure failed, see $clog"; }
  printf '%s\n' "$want" > "$build/.fracas-options"
  stage_end
  stage_start "$name: build + install (-j$jobs)"
  rm -f "$stamp"
  cmake --build "$build" -j "$jobs" > "$blog" 2>&1 \
    || { tail -n 60 "$blog"; die "$name: build failed, see $blog"; }
  cmake --install "$build" > "$build/fracas-install.log" 2>&1 \
    || { tail -n 30 "$build/fracas-install.log"; die "$name: install failed"; }
  printf '%s\n' "$want" > "$stamp"
  stage_end
}

# Options shared by both stages. Debian built Kokkos (inside Trilinos) with: devices SERIAL only,
# C++14, LIBDL on, no HWLOC/LIBRT/MEMKIND, COMPLEX_ALIGN off, no Kokkos_ARCH (generic x86-64), shared
# libs, -O2. We keep all of that except: +OpenMP, C++17 (Fracas' standard), Release (-O3 -DNDEBUG).
common_args=(
  -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_CXX_STANDARD=17
  -DCMAKE_CXX_EXTENSIONS=OFF
  -DBUILD_SHARED_LIBS=ON
)

# --- Stage 1: standalone Kokkos (packages/kokkos is a complete CMake project) -----------------------

kokkos_args=(
  "${common_args[@]}"
  -DCMAKE_CXX_COMPILER=c++             # Kokkos itself needs no MPI
  -DCMAKE_INSTALL_RPATH="$kokkos_prefix/lib"
  -DKokkos_ENABLE_SERIAL=ON
  -DKokkos_ENABLE_OPENMP=ON
  -DKokkos_ENABLE_COMPLEX_ALIGN=OFF    # layout of Kokkos::complex: standalone default ON, Trilinos' OFF
  -DKokkos_ENABLE_LIBDL=ON
  -DKokkos_ENABLE_HWLOC=OFF
  -DKokkos_ENABLE_LIBRT=OFF
  -DKokkos_ENABLE_MEMKIND=OFF
  -DKokkos_ENABLE_TESTS=OFF
  -DKokkos_ENABLE_EXAMPLES=OFF
)

t_all=$EPOCHREALTIME
if ! is_current "$kokkos_prefix" "${kokkos_args[@]}"; then
  stage_start "source (trilinos $deb_version: packages/kokkos)"
  extract_paths packages/kokkos
  stage_end
  src_kv=$(sed -n 's/.*set(Kokkos_VERSION_\(MAJOR\|MINOR\|PATCH\) \([0-9]*\)).*/\2/p' \
    "$src_dir/packages/kokkos/CMakeLists.txt" | awk '{printf "%s%d", (NR > 1 ? "." : ""), $1}')
  [ "$src_kv" = "$kokkos_version" ] || die "source Kokkos $src_kv != installed $kokkos_version"
fi
build_stage "kokkos $kokkos_version (Serial+OpenMP)" "$src_dir/packages/kokkos" \
  "$kokkos_build" "$kokkos_prefix" "${kokkos_args[@]}"

# --- Stage 2 (optional): Teuchos + KokkosKernels + Tpetra via Trilinos' TriBITS ---------------------
# Trilinos 13.2 has no external-Kokkos option (Kokkos is not in its TPLsList), so this prefix carries
# its own Kokkos, built from the same sources with the same options (libs named kokkoscore etc. too).

if [ "$with_tpetra" -eq 1 ]; then
  tri_args=(
    "${common_args[@]}"
    -DCMAKE_C_COMPILER=mpicc                         # as Debian: Open MPI wrappers around gcc/g++
    -DCMAKE_CXX_COMPILER=mpicxx
    -DCMAKE_INSTALL_RPATH="$tri_prefix/lib"
    -DTrilinos_ASSERT_MISSING_PACKAGES=OFF          # we unpack only the packages below
    -DTrilinos_ENABLE_ALL_PACKAGES=OFF
    -DTrilinos_ENABLE_ALL_OPTIONAL_PACKAGES=OFF
    -DTrilinos_ENABLE_Tpetra=ON
    -DTrilinos_ENABLE_Epetra=OFF
    -DTrilinos_ENABLE_TpetraTSQR=OFF
    -DTrilinos_ENABLE_TESTS=OFF
    -DTrilinos_ENABLE_EXAMPLES=OFF
    -DTrilinos_ENABLE_Fortran=OFF
    -DTrilinos_ENABLE_OpenMP=ON
    -DTrilinos_ENABLE_EXPLICIT_INSTANTIATION=ON
    -DTPL_ENABLE_MPI=ON
    -DTPL_ENABLE_BLAS=ON
    -DTPL_ENABLE_LAPACK=ON
    -DTPL_ENABLE_Boost=OFF
    -DKokkos_ENABLE_SERIAL=ON
    -DKokkos_ENABLE_OPENMP=ON
    -DKokkos_ENABLE_COMPLEX_ALIGN=OFF
    -DTpetra_ENABLE_DEPRECATED_CODE=ON               # as Debian's Tpetra
    -DTpetra_INST_SERIAL=ON
    -DTpetra_INST_OPENMP=ON
    -DTpetra_INST_DOUBLE=ON
    -DTpetra_INST_FLOAT=OFF
    -DTpetra_INST_COMPLEX_DOUBLE=OFF
    -DTpetra_INST_COMPLEX_FLOAT=OFF
    -DTpetra_INST_INT_INT=OFF
    -DTpetra_INST_INT_LONG=OFF
    -DTpetra_INST_INT_LONG_LONG=ON
    -DTpetra_INST_INT_UNSIGNED=OFF
    -DTpetra_INST_INT_UNSIGNED_LONG=OFF
    -DKokkosKernels_INST_DOUBLE=ON                   # what Tpetra needs; offsets int+size_t (default)
    -DKokkosKernels_INST_FLOAT=OFF
    -DKokkosKernels_INST_COMPLEX_DOUBLE=OFF
    -DKokkosKernels_INST_COMPLEX_FLOAT=OFF
    -DKokkosKernels_INST_ORDINAL_INT=ON
    -DKokkosKernels_INST_EXECSPACE_SERIAL=ON
    -DKokkosKernels_INST_EXECSPACE_OPENMP=ON
  )
  if ! is_current "$tri_prefix" "${tri_args[@]}"; then
    stage_start "source (trilinos $deb_version: TriBITS + teuchos, kokkos-kernels, tpetra)"
    # Top-level TriBITS project files, the four packages, and what configure reads besides. Without
    # Copyright.txt TriBITS silently skips Trilinos_version.h, which Tpetra_Version.cpp includes.
    extract_paths CMakeLists.txt CTestConfig.cmake Copyright.txt LICENSE PackagesList.cmake \
      ProjectName.cmake README RELEASE_NOTES TPLsList.cmake Version.cmake cmake commonTools/build_stats \
      packages/Trilinos_DLLExportMacro.h.in packages/kokkos packages/teuchos packages/kokkos-kernels \
      packages/tpetra
    stage_end
  fi
  build_stage "trilinos $upstream_version (Teuchos, KokkosKernels, Tpetra; OpenMP+Serial)" "$src_dir" \
    "$tri_build" "$tri_prefix" "${tri_args[@]}"
fi

log "total: $(since "$t_all") s"
echo "FRACAS_KOKKOS_OPENMP_PREFIX=$kokkos_prefix"
[ "$with_tpetra" -eq 0 ] || echo "FRACAS_TRILINOS_OPENMP_PREFIX=$tri_prefix"
