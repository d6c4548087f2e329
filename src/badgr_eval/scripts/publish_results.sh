# Sourced by `experiments`, `self_improvement` and `general_model` (not run): the one way a run becomes a
# canonical folder, and the stage tools' shared checks.
#
# publish RUN_DIR DEST_DIR [--map PREFIX=NAME ...]: RUN_DIR's summary.json and summary.md (with provenance), experiment.yaml,
# figures and records/ (what `rosrun badgr_eval compare` matches a candidate against) as DEST_DIR, staged
# beside it and swapped in, so an interrupted copy leaves the previous folder; DEST_DIR's previous content
# is replaced (history belongs in results/archive/). Machine paths are scrubbed (badgr_eval.scrub; the
# optional maps name further folders, e.g. where the candidates' models were made).
publish() {
  local run="$1" dst="$2"
  shift 2
  local tmp
  tmp="$(dirname "$dst")/.$(basename "$dst").new"
  rm -rf "$tmp"
  mkdir -p "$tmp/records"
  cp "$run/summary.json" "$run/summary.md" "$run/experiment.yaml" "$run"/fig_*.png "$tmp/"
  cp "$run"/records/*.json "$tmp/records/"
  # no machine paths in a committed folder: the run directory becomes RUN, the checkout REPO, home ~
  local maps=(--map "$(cd "$run" && pwd)=RUN" --map "$(readlink -f "$run")=RUN" "$@")
  case "${HOME:-}" in /?*) maps+=(--map "$HOME=~");; esac
  local repo
  repo="$(git -C "$(dirname "$dst")" rev-parse --show-toplevel 2>/dev/null || true)"
  if [ -n "$repo" ]; then maps+=(--map "$repo=REPO"); fi
  python3 -m badgr_eval.scrub "$tmp" "${maps[@]}" >/dev/null
  rm -rf "$dst"
  mv "$tmp" "$dst"
}

# usage: the sourcing tool's header comment (from line 2 to the first line that is not a comment) as its
# usage text, on stderr, and exit 2
usage() {
  awk 'NR > 1 && !/^#/ {exit} NR > 1 {sub(/^# ?/, ""); print}' "$0" >&2
  exit 2
}

# need FILE STAGE: refuse to go on without an earlier stage's output
need() {
  [ -f "$1" ] || { echo "$(basename "$0"): $1 is missing: run stage $2 first" >&2; exit 2; }
}
