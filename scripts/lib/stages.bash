# Stage timings for scripts/test, scripts/fuzz and .ci/run (sourced, not run).
#
#   ggk_stage NAME COMMAND...   runs COMMAND, prints "stage NAME: S s" (and the compiler cache's
#                               hits and misses during it) to stderr, and appends the same to
#                               $GGK_STAGE_LOG when it is set (.ci/run prints that file as a
#                               table at the end). Returns COMMAND's status.
#   ggk_stage_table FILE        prints the table of a stage log.
#   ggk_slowest_tests LOG N     the N slowest tests of a ctest output log, slowest first.

# "hits misses uncacheable" of ccache's counters, or nothing without ccache.
_ggk_ccache_counts() {
  command -v ccache >/dev/null 2>&1 || return 0
  ccache --print-stats 2>/dev/null | awk -F'\t' '
    $1 == "direct_cache_hit" || $1 == "preprocessed_cache_hit" { hits += $2 }
    $1 == "cache_miss" { misses += $2 }
    $1 == "could_not_use_precompiled_header" || $1 == "unsupported_compiler_option" ||
    $1 == "compile_failed" { other += $2 }
    END { printf "%d %d %d\n", hits, misses, other }'
}

# The ccache column for a stage: "hits/calls (rate%)" or "-" when nothing was compiled.
_ggk_ccache_delta() {
  local before=$1 after=$2
  [ -n "$before" ] && [ -n "$after" ] || { echo "-"; return; }
  awk -v b="$before" -v a="$after" 'BEGIN {
    split(b, x, " "); split(a, y, " ")
    hits = y[1] - x[1]; misses = y[2] - x[2]; other = y[3] - x[3]; calls = hits + misses
    if (calls == 0) { print "-"; exit }
    line = sprintf("%d/%d hits (%.1f%%)", hits, calls, 100 * hits / calls)
    if (other > 0) line = line sprintf(", %d uncached", other)
    print line }'
}

ggk_stage() {
  local name=$1
  shift
  local before after start end status=0
  before=$(_ggk_ccache_counts)
  start=$(date +%s.%N)
  "$@" || status=$?
  end=$(date +%s.%N)
  after=$(_ggk_ccache_counts)
  local seconds cache
  seconds=$(awk -v s="$start" -v e="$end" 'BEGIN { printf "%.1f", e - s }')
  cache=$(_ggk_ccache_delta "$before" "$after")
  if [ "$status" -eq 0 ]; then
    echo "stage $name: ${seconds} s, ccache $cache" >&2
  else
    echo "stage $name: ${seconds} s, ccache $cache, FAILED (status $status)" >&2
  fi
  if [ -n "${GGK_STAGE_LOG:-}" ]; then
    printf '%s\t%s\t%s\t%s\n' "$name" "$seconds" "$cache" "$([ "$status" -eq 0 ] && echo ok || echo FAILED)" \
      >>"$GGK_STAGE_LOG"
  fi
  return "$status"
}

ggk_stage_table() {
  local file=$1
  [ -s "$file" ] || return 0
  awk -F'\t' '
    BEGIN { printf "%-22s %9s  %-8s %s\n", "stage", "seconds", "status", "compiler cache" }
    {
      printf "%-22s %9.1f  %-8s %s\n", $1, $2, $4, $3; total += $2
      if (split($3, parts, /[\/ ]/) >= 2 && parts[2] > 0) { hits += parts[1]; calls += parts[2] }
    }
    END {
      cache = calls > 0 ? sprintf("%d/%d hits (%.1f%%)", hits, calls, 100 * hits / calls) : "-"
      printf "%-22s %9.1f  %-8s %s\n", "total", total, sprintf("%.1f min", total / 60), cache
    }' "$file"
}

# ctest prints "  12/404 Test  #12: core.Random.Seeded ......   Passed    0.01 sec".
# The last step reads all its input: a `head` that exits early would leave sort writing into a
# closed pipe, and under `set -o pipefail` its SIGPIPE (exit 141) fails the caller at random.
ggk_slowest_tests() {
  local log=$1 count=$2
  { grep -E 'Test +#[0-9]+: ' "$log" || true; } |
    sed -E 's/^.*Test +#[0-9]+: ([^ ]+) .* ([0-9.]+) sec$/\2 \1/' |
    sort -rn | awk -v count="$count" 'NR <= count'
}
