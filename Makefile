# The two commands of the README:
#   make run   installs what is missing, builds, runs the main job
#   make test  the same, then the whole test suite
# Other targets: build, bench, studio (the web studio over examples/), sanitize (tests under ASan+UBSan), clean.

BUILD      ?= build
SAN_BUILD  ?= build-sanitize
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_TYPE ?= Release
# ccache (installed by `make test`'s deps) keeps the second and later builds short; plain g++ where it
# is missing (a fresh machine's `make run`).
LAUNCHER   = $(if $(shell command -v ccache 2>/dev/null),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache,)
# Paths relative to the clone, so that a fresh clone in another folder (CI's) still hits the cache.
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := true

.PHONY: all deps deps-run configure configure-run build build-run run test sanitize bench studio clean

all: build

# `make run` needs the compiler, the libraries and node for the page; `make test` adds GoogleTest,
# Google Benchmark, chromium, ccache and python3 (scripts/install-deps.sh says which is which).
deps-run:
	@bash scripts/install-deps.sh run

deps:
	@bash scripts/install-deps.sh test

# One build folder for both: MNEMO_TESTS=OFF leaves tests/ and bench/ out of the configuration (no
# GoogleTest needed), ON brings them back; the library's objects are the same either way.
configure-run: deps-run
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(CMAKE_TYPE) -DMNEMO_TESTS=OFF $(LAUNCHER) > /dev/null

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(CMAKE_TYPE) -DMNEMO_TESTS=ON $(LAUNCHER) > /dev/null

# The main job's programs only: the `mnemo` binary and the studio's page.
build-run: configure-run
	@cmake --build $(BUILD) -j $(JOBS)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

run: build-run
	@bash scripts/main-job.sh $(BUILD)/mnemo

test: build
	@bash scripts/main-job.sh $(BUILD)/mnemo
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

sanitize: deps
	@cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMNEMO_SANITIZE=ON -DMNEMO_TESTS=ON $(LAUNCHER) > /dev/null
	@cmake --build $(SAN_BUILD) -j $(JOBS)
	@cd $(SAN_BUILD) && ctest --output-on-failure -j $(JOBS) -L sanitize

# The web studio over examples/ (open the address it prints, http://127.0.0.1:PORT/?token=...; Ctrl-C ends it).
studio: build-run
	@$(BUILD)/mnemo studio examples

bench: build
	@bash bench/run-slugsin.sh $(BUILD)/mnemo

clean:
	rm -rf $(BUILD) $(SAN_BUILD)
