# Sourced by `experiments` and `self_improvement` (not run): the one way a run becomes a canonical folder.
# publish RUN_DIR DEST_DIR: RUN_DIR's summary.json and summary.md (with provenance), experiment.yaml,
# figures and records/ (what `rosrun badgr_eval compare` matches a candidate against) as DEST_DIR, staged
# beside it and swapped in, so an interrupted copy leaves the previous folder; DEST_DIR's previous content
# is replaced (history belongs in results/archive/).
publish() {
  local run="$1" dst="$2"
  local tmp
  tmp="$(dirname "$dst")/.$(basename "$dst").new"
  rm -rf "$tmp"
  mkdir -p "$tmp/records"
  cp "$run/summary.json" "$run/summary.md" "$run/experiment.yaml" "$run"/fig_*.png "$tmp/"
  cp "$run"/records/*.json "$tmp/records/"
  rm -rf "$dst"
  mv "$tmp" "$dst"
}
