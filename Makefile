# placard_discovery: the two commands a user needs.
#   make demo   set up if needed, then IFE in the default simulated building -> results/demo/
#   make test   set up if needed, then every test (gtest, pytest, rostest)
.PHONY: setup build test demo clean

setup:
	bash tools/setup.sh

build: setup

test: setup
	bash tools/run_tests.sh

demo: setup
	bash tools/demo.sh

clean:
	rm -rf .ws
