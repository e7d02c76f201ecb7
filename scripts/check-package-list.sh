#!/usr/bin/env bash
# check-package-list.sh BUILD_DIR: fails when CMake found a library in a package that
# scripts/setup-debian.sh does not install (the ctest test package_list).
#
# Each file is mapped to the Debian package that ships it (dpkg's file lists, following symlinks such
# as Debian's alternatives to the first file a package ships), and two rules hold:
# 1. What the project asks for by name, each find_package(NAME)'s config folder or found file in
#    CMakeCache.txt and each pkg_check_modules module's .pc file, comes from a package the list names.
# 2. Every library on a link line in build.ninja (a path, or -lNAME as the compiler finds it) comes from
#    a package the list names or one they depend on (Depends and Pre-Depends, recursively): what an
#    install of the list brings. A library that a package's interface names but that nothing the list
#    names pulls in (ipopt.pc's -llapack) fails here.
set -euo pipefail

build=$(cd "${1:?usage: check-package-list.sh BUILD_DIR}" && pwd)
src=$(cd "$(dirname "$0")/.." && pwd)
cache=$build/CMakeCache.txt
ninja=$build/build.ninja
for f in "$cache" "$ninja"; do
  [ -f "$f" ] || { echo "package_list: no $f (configure with a preset first)" >&2; exit 2; }
done

mapfile -t listed < <(bash "$src/scripts/setup-debian.sh" --list)
declare -A in_list=() in_closure=()
for p in "${listed[@]}"; do in_list[$p]=1; done
while read -r p; do in_closure[$p]=1; done < <(apt-cache depends --recurse --installed --no-recommends \
  --no-suggests --no-conflicts --no-breaks --no-replaces --no-enhances "${listed[@]}" | grep -v '^ ')

failures=0
fail() {
  echo "package_list: $*"
  failures=$((failures + 1))
}

# What to check, as "RULE<TAB>WHAT<TAB>PATH": RULE is `list` (rule 1) or `closure` (rule 2).
items=()

# The project's CMake files without comments, as one line.
cmake_text=$(find "$src/CMakeLists.txt" "$src/cmake" "$src/src" "$src/tests" \
  \( -name CMakeLists.txt -o -name '*.cmake' \) -exec sed 's/#.*//' {} + | tr '\n' ' ')

# Rule 1: each find_package name, through what the cache says it found (NAME_DIR, NAME_*:FILEPATH).
while read -r name; do
  while IFS= read -r path; do
    items+=("list	find_package($name)	$path")
  done < <(awk -F= -v n="$name" 'index($1, n "_") == 1 && $2 ~ /^\// &&
             ($1 == n "_DIR:PATH" || $1 ~ /:FILEPATH$/) { print $2 }' "$cache")
done < <(grep -oE 'find_package\( *[A-Za-z0-9_.+-]+' <<<"$cmake_text" | sed 's/.*( *//' | sort -u)

# Rule 1: each pkg_check_modules module, through its .pc file.
while read -r module; do
  if pc=$(pkg-config --path "$module" 2>/dev/null); then
    items+=("list	pkg_check_modules($module)	$pc")
  else
    fail "pkg_check_modules: pkg-config finds no module $module"
  fi
done < <(grep -oE 'pkg_check_modules\([^)]*\)' <<<"$cmake_text" | sed 's/^[^(]*( *//; s/)$//' |
  awk '{ for (i = 2; i <= NF; i++) print $i }' |
  grep -vxE 'REQUIRED|QUIET|IMPORTED_TARGET|GLOBAL|NO_CMAKE_PATH|NO_CMAKE_ENVIRONMENT_PATH' |
  sed 's/[<>=].*//' | sort -u)

# Rule 2: the libraries on the link lines; -lNAME is the file the compiler's linker search finds.
cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$cache")
while read -r item; do
  if [[ $item == -l* ]]; then
    path=$("$cxx" -print-file-name="lib${item#-l}.so")
    [[ $path == /* ]] || path=$("$cxx" -print-file-name="lib${item#-l}.a")
    if [[ $path == /* ]]; then
      items+=("closure	link line ($item)	$(realpath -ms "$path")")
    else
      fail "link line: the compiler finds no library for $item"
    fi
  else
    items+=("closure	link line	$item")
  fi
done < <(sed -n 's/^ *LINK_LIBRARIES = //p' "$ninja" | tr ' ' '\n' | grep -E '^(/|-l)' |
  grep -v "^$build/" | sort -u)

# The paths to look a file up by, in order: itself, then each symlink's target (an alternative such
# as liblapack.so leads through /etc/alternatives to the file a package ships), each with and without
# /usr (Debian 12 merges /lib into /usr/lib; dpkg knows a file by the path its package ships).
chain() {
  local path=$1 hop target
  for hop in 1 2 3 4 5 6 7 8; do
    printf '%s\n' "$path" "${path#/usr}" "/usr${path#/usr}"
    [ -L "$path" ] || return 0
    target=$(readlink "$path")
    [[ $target == /* ]] || target=$(dirname "$path")/$target
    path=$(realpath -ms "$target")
  done
}

# owner[PATH]: the packages that ship PATH, from one pass over dpkg's file lists.
declare -A owner=()
while IFS=$'\t' read -r list path; do
  pkg=${list##*/}
  pkg=${pkg%.list}
  owner[$path]+="${pkg%%:*} "
done < <(for item in "${items[@]}"; do chain "${item##*	}"; done | sort -u |
  grep -HFx -f - /var/lib/dpkg/info/*.list | sed 's/\.list:/.list\t/')

for item in "${items[@]}"; do
  IFS=$'\t' read -r rule what path <<<"$item"
  pkgs=
  while read -r p; do
    pkgs=${owner[$p]:-}
    [ -z "$pkgs" ] || break
  done < <(chain "$path")
  if [ -z "$pkgs" ]; then
    fail "$what: $path is in no Debian package"
    continue
  fi
  ok=
  for p in $pkgs; do
    if [ -n "${in_list[$p]:-}" ] || { [ "$rule" = closure ] && [ -n "${in_closure[$p]:-}" ]; }; then ok=1; fi
  done
  if [ -n "$ok" ]; then continue; fi
  pkgs=${pkgs% }
  if [ "$rule" = list ]; then
    fail "$what: $path is in $pkgs, which scripts/setup-debian.sh does not name"
  else
    fail "$what: $path is in $pkgs, which neither scripts/setup-debian.sh's list nor what it depends on installs"
  fi
done

if [ "$failures" -ne 0 ]; then
  echo "package_list: $failures problem(s); name the package in scripts/setup-debian.sh"
  exit 1
fi
echo "package_list: the ${#items[@]} files CMake found come from scripts/setup-debian.sh's ${#listed[@]} packages"
