# The two commands of the README:
#   make demo   install + build what is missing, then run the default coupled demo
#   make test   install + build what is missing, then run the default test suite
# Everything is idempotent; a second call only re-checks.
#   make test-cluster   a study as a job array on a local SLURM (installs slurm-wlm; not in `test`)

PY := /usr/bin/python3          # Debian's Python, the one YADE runs on
DEMO ?= scour-demo
OUT ?= runs/demo

.PHONY: deps build test test-slow test-cluster demo clean

deps:
	bash tools/install_system.sh
	bash tools/install_python.sh

build: deps
	bash tools/build_foam.sh

test: build
	$(PY) -m pytest -m "not slow and not cluster" tests

test-slow: build
	$(PY) -m pytest -m "slow and not cluster" tests

# tests/cluster/: slurmctld + slurmd on this host, started and stopped by the test
# (tools/slurm_local.sh); root or sudo, as for `make deps`
test-cluster: build
	bash tools/slurm_local.sh install
	$(PY) -m pytest -m cluster -s tests/cluster

demo: build
	$(PY) -m scour run $(DEMO) --out $(OUT)

clean:
	rm -rf build runs foam_coupling/src/*/lnInclude
