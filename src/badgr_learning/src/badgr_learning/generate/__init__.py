"""`generate`: labelled data at machine speed, no ROS in between (issue #27, item 1).

A plan (world types x seeds x duration) is run world by world with the simulator in-process, the
collector's state machine driving it, the detectors' C++ cores labelling it, and export's labelling and
file schema writing it:

* :mod:`.plan`: the plan YAML, validated, expanded into world runs, and sharded.
* :mod:`.detectors`: the detectors of one run (badgr_drivers.cores), fed like the nodelets are.
* :mod:`.world_run`: one world run: simulator + collector + detectors -> the streams export would read.
* :mod:`.writer`: streams -> export's labels -> one dataset file; its manifest entry.
* :mod:`.manifest`: the dataset's manifest (every file's sha256), resumption and `--verify`.
* :mod:`.runner`: the run over the plan (jobs, shards, resumption, disk check, progress), `--verify`.
* :mod:`.cli`: `rosrun badgr_learning generate`.
"""
