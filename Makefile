# The two commands of the README:
#   make demo   install + build what is missing, then run the default coupled demo
#   make test   install + build what is missing, then run the default test suite
# Everything is idempotent; a second call only re-checks.

PY := /usr/bin/python3          # Debian's Python, the one YADE runs on
DEMO ?= scour-demo
OUT ?= runs/demo

.PHONY: deps build test test-slow demo clean

deps:
	bash tools/install_system.sh
	bash tools/install_python.sh

build: deps
	bash tools/build_foam.sh

test: build
	$(PY) -m pytest -m "not slow" tests

test-slow: build
	$(PY) -m pytest -m slow tests

demo: build
	$(PY) -m scour run $(DEMO) --out $(OUT)

clean:
	rm -rf build runs foam_coupling/src/*/lnInclude
