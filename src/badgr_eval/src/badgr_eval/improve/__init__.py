"""The self-improvement loop (paper, "Self-improvement"): collect -> export -> fine-tune -> evaluate -> keep.

`rosrun badgr_eval improve LOOP.yaml --out DIR` (badgr_eval.cli.improve_main; schema: README_improve.md).
ROS-free: the loop and its stage bookkeeping are plain Python; the real stages start the project's own tools
(generate or collect_many, export, train as subprocesses or library calls, the experiment runner) and are
imported lazily, so tests replace them with small callables (``Loop(..., stages={...})``). One job per
module:

    errors      the loop's exceptions (bad input, refused, a failed stage)
    config      the loop YAML: defaults and validation (world and method entries through badgr_eval.entries)
    contract    the starting model and dataset agree with the training config
    manifest    the stage engine: a stage's manifest, skip / resume / start over, file references
    holdout     which of a round's new dataset files are held out
    decide      keep or reject a round's model by its evaluation
    report      a round's report and the loop's summary (JSON records, markdown)
    stages      the four real stages (collect: generate or collect_many; export; train; evaluate)
    loop        the rounds: each round's collection plan, the stages in order, the disk check

Layout of DIR:
    loop.yaml                          the loop as given (copied)
    round_00/evaluate.stage.json       the starting model on the target experiment ("before" of round 1)
    round_00/evaluate/                 its run directory (experiment.yaml, records/, summary.json)
    round_NN/collect.stage.json        one manifest per stage: status, inputs (+ their sha256), outputs
    round_NN/collect/                  generate (collect.via generate, the default): plan.yaml (one run
                                       per chunk) and generate.log; its files go straight into DIR/dataset.
                                       via ros: plan.yaml, worlds/, one collect_many run per chunk (bags)
    round_NN/export.stage.json         generate: its files passed through (from DIR/dataset's manifest).
                                       ros: export of every bag collected so far into DIR/dataset (only the
                                       new bags are exported: export skips a bag already exported with the
                                       same settings, and relabels all of them when the settings change)
    round_NN/train/                    data/ (links to the starting and the loop's dataset files),
                                       config.yaml,
                                       run/ (the train run: model.pt, metrics.json, checkpoints/), train.log
    round_NN/evaluate/                 the candidate on the target experiment
    round_NN/decide.stage.json         keep or reject, and why
    round_NN/report.json, report.md    data added, holdout metrics, success before / after
    dataset/                           the loop's dataset files (*.h5, manifest.json): generated or exported
    summary.json, summary.md           every round, the final model

A stage whose manifest says done with the same inputs (checksums of files, hashes of configs) and whose
recorded output files are still there with the same checksums is skipped. A stage that was running when
the process died is run again with ``ctx.resume`` true and its work directory kept: generate skips the
finished runs, collect_many collects only what is missing, export skips what it exported, train continues
from checkpoints/last.pt, the runner skips recorded episodes. A stage whose inputs changed starts over in
an empty work directory (collection keeps its bags and generated files: generate regenerates a file only
when its plan entry changed).
"""
