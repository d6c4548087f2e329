# Sourced by `experiments` and `self_improvement` (not run): the one way a run becomes a canonical folder.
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
