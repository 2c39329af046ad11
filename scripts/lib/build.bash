# Shared by scripts/test, scripts/demo and scripts/fuzz (sourced, not run).
#
#   ggk_fresh_build_dir DIR [CXX]   a build folder configured with another generator than Ninja
#                                   (Unix Makefiles, before the switch), or with another C++
#                                   compiler than CXX (the sanitizer build before it moved to
#                                   clang), is configured afresh: CMake refuses to change either
#                                   in an existing folder.
ggk_fresh_build_dir() {
  local dir=$1 cxx=${2:-} cache="$1/CMakeCache.txt" reason=""
  [ -f "$cache" ] || return 0
  if ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$cache"; then
    reason="another generator"
  elif [ -n "$cxx" ]; then
    local configured
    configured=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$cache" | head -n 1)
    [ "$(basename "${configured:-none}")" = "$cxx" ] || reason="another compiler (${configured:-none})"
  fi
  if [ -n "$reason" ]; then
    echo "$(basename "$0"): $dir/ was configured with $reason; configuring it afresh" >&2
    rm -rf "$cache" "$dir/CMakeFiles"
  fi
}
