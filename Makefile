# The two commands of the README's quick start, and what they stand on.
# Both set everything up on a fresh Debian machine: missing packages are
# installed with apt-get (as root, or through sudo).

BUILD ?= build
JOBS ?= $(shell nproc)
DEBIAN_PACKAGES := cmake make g++ libpugixml-dev libeigen3-dev catch2 libfmt-dev libcli11-dev libxml2-utils
DEMO_OUT ?= out/fig13

.PHONY: setup build demo test clean

setup:
	@missing=""; for p in $(DEBIAN_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo
	cmake --build $(BUILD) -j $(JOBS)

# The main job on the shipped reference chart: Fig. 13, the DEML chart emulating a pendulum on S120 drives.
demo: build
	./$(BUILD)/fbchart run charts/experiments/fig13.xml --out $(DEMO_OUT) --force

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD)

# Benchmarks, on demand only: a Release build (-O2) in its own folder; prints the figures and their
# ratios to the baselines (docs/performance.md). BENCH_ARGS go to Google Benchmark, e.g.
# make bench BENCH_ARGS='--benchmark_filter="engine|hand"'
BENCH_BUILD ?= build-bench
BENCH_ARGS ?=
.PHONY: bench
bench:
	@$(MAKE) --no-print-directory setup DEBIAN_PACKAGES="$(DEBIAN_PACKAGES) libbenchmark-dev"
	cmake -S . -B $(BENCH_BUILD) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
	  -DFBCHART_BENCH=ON -DBUILD_TESTING=OFF
	cmake --build $(BENCH_BUILD) -j $(JOBS) --target fbchart_bench
	./$(BENCH_BUILD)/bench/fbchart_bench $(BENCH_ARGS)
