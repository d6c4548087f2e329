"""badgr_eval: the experiment runner of the BADGR stack (episodes, records, summaries, figures, pairs)."""
