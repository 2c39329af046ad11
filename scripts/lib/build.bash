# Shared by scripts/test, scripts/demo and scripts/fuzz (sourced, not run).
#
#   ggk_use_ninja DIR   a build folder configured before the switch to Ninja (Unix Makefiles) is
#                       configured afresh: CMake refuses to change a folder's generator.
ggk_use_ninja() {
  local dir=$1
  if [ -f "$dir/CMakeCache.txt" ] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$dir/CMakeCache.txt"; then
    echo "$(basename "$0"): $dir/ was configured with another generator; configuring it afresh with Ninja" >&2
    rm -rf "$dir/CMakeCache.txt" "$dir/CMakeFiles"
  fi
}
