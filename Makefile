# The two commands of the README:
#   make run   installs what is missing, builds, runs the main job
#   make test  the same, then the whole test suite
# Other targets: build, bench, studio (the web studio over examples/), sanitize (tests under ASan+UBSan), clean.

BUILD      ?= build
SAN_BUILD  ?= build-sanitize
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_TYPE ?= Release
# ccache (installed by deps) keeps the second and later builds short; plain g++ where it is missing.
LAUNCHER   = $(if $(shell command -v ccache 2>/dev/null),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache,)
# Paths relative to the clone, so that a fresh clone in another folder (CI's) still hits the cache.
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := true

.PHONY: all deps configure build run test sanitize bench studio clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(CMAKE_TYPE) $(LAUNCHER) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

run: build
	@bash scripts/main-job.sh $(BUILD)/mnemo

test: build
	@bash scripts/main-job.sh $(BUILD)/mnemo
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

sanitize: deps
	@cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMNEMO_SANITIZE=ON $(LAUNCHER) > /dev/null
	@cmake --build $(SAN_BUILD) -j $(JOBS)
	@cd $(SAN_BUILD) && ctest --output-on-failure -j $(JOBS) -L sanitize

# The web studio over examples/ (open the address it prints, http://127.0.0.1:PORT/?token=...; Ctrl-C ends it).
studio: build
	@$(BUILD)/mnemo studio examples

bench: build
	@bash bench/run-slugsin.sh $(BUILD)/mnemo

clean:
	rm -rf $(BUILD) $(SAN_BUILD)
