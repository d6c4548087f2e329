# BADGR stack. Every target does its own set-up (idempotent, seconds when already done).
#   make test      set up, build, run every test tier, print "N passed, N failed"
#   make test-fast set up, build, then the edit loop's tests: core gtests, pytest (no `slow`), lint (~2-3 min)
#   make demo      set up, build, run the simulated navigation demo headless
#   make bench     set up, build, run every benchmark in bench/ (B=<name> runs bench/<name>.py alone)
#   make experiments  set up, build, run the committed experiments and write their canonical folders
#                  src/badgr_eval/experiments/results/<name>/ (E=<name> runs one; JOBS, SHARD passed on)
SHELL := /bin/bash
.DEFAULT_GOAL := build
B ?=
E ?=

.PHONY: setup build test test-fast bench demo clean lint experiments

setup:
	@scripts/install

build: setup
	@scripts/build

test: build
	@scripts/test

test-fast: build
	@scripts/test --fast

lint: build
	@scripts/test --lint-only

bench: build
	@scripts/bench $(B)

demo: build
	@scripts/demo

experiments: build
	@. scripts/env.sh && src/badgr_eval/scripts/experiments $(E)

clean:
	rm -rf build devel install .test_results .ros_home
