# Adam: the two set-up commands are `make demo` and `make test`. Both install the Debian
# packages that are missing, configure CMake (Release, in build/) and build first.

BUILD   ?= build
# one clang build with ASan + UBSan serves the sanitized test suite and the fuzz targets
SANITIZE_BUILD ?= build-sanitize
FUZZ_BUILD   := $(SANITIZE_BUILD)
FUZZ_SECONDS ?= 300
FUZZ_TARGETS := script simulate config checkpoint
FUZZ_SCRIPT_RUNS ?= 1000000
JOBS    ?= $(shell nproc)
ADAM    := $(BUILD)/adam

# Debian packages needed to build and run; the tests need a few more
PACKAGES      := cmake make g++ pkg-config libeigen3-dev libcli11-dev libtomlplusplus-dev \
                 nlohmann-json3-dev libode-dev libosmesa6-dev libopencv-dev libavformat-dev libpng-dev ffmpeg \
                 libkainjow-mustache-dev libopenmpi-dev openmpi-bin libgtest-dev libbenchmark-dev \
                 libboost-math-dev libjs-three
TEST_PACKAGES := $(PACKAGES) chromium clang-14 libclang-rt-14-dev
# the exports are read back by MuJoCo and by check_urdf
TEST_PACKAGES += libmujoco-dev liburdfdom-tools
# the 3D replay is tested in Firefox too, on a virtual X display (tests/support/firefox.h)
TEST_PACKAGES += firefox-esr xvfb xauth

# OpenCV films H.264 through GStreamer's x264enc and mp4mux (src/video/video_writer.h)
PACKAGES      += gstreamer1.0-plugins-good gstreamer1.0-plugins-ugly
TEST_PACKAGES += gstreamer1.0-plugins-good gstreamer1.0-plugins-ugly

# the tests read reports back with libxml2, and every build configures the tests
PACKAGES      += libxml2-dev
TEST_PACKAGES += libxml2-dev

# installs what `dpkg -s` does not know, in one apt-get call (sudo when not root)
define install_missing
	@missing=""; \
	for p in $(1); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "Installing missing Debian packages:$$missing"; \
	  if [ "$$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi; \
	  $$sudo apt-get update -q && \
	  $$sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing; \
	fi
endef

.PHONY: all deps test-deps build demo test sanitize-configure test-sanitize bench fuzz fuzz-build clean

all: build

deps:
	$(call install_missing,$(PACKAGES))

test-deps:
	$(call install_missing,$(TEST_PACKAGES))

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DADAM_WARNINGS_AS_ERRORS=ON
	cmake --build $(BUILD) -j $(JOBS)

# the main job: a short co-evolution run, its report at the end (the previous demo run
# in out/demo is replaced)
demo: build
	@rm -rf out/demo
	$(ADAM) evolve examples/demo.toml --out out/demo
	@echo "report: $(CURDIR)/out/demo/report/index.html"

test: test-deps build fuzz-build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)
	$(MAKE) --no-print-directory fuzz FUZZ_SECONDS=30 FUZZ_SCRIPT_RUNS=

sanitize-configure: test-deps
	CC=clang-14 CXX=clang++-14 cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DADAM_FUZZ=ON -DADAM_WARNINGS_AS_ERRORS=ON

# the whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (leaks reported too);
# intercept_tls_get_addr=0: clang 14's interceptor takes a thread's dynamic TLS block that
# malloc placed 16 bytes past a page for a pre-2.19 glibc header, and LeakSanitizer's scan
# at exit then dies on the garbage range it reads (docs/platform.md, "Sanitizers")
test-sanitize: sanitize-configure
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp \
	  ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j $(JOBS)

# the libFuzzer targets, in the sanitizer build
fuzz-build: sanitize-configure
	cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target fuzz_targets

# (the script target runs until it has executed FUZZ_SCRIPT_RUNS inputs; empty: for FUZZ_SECONDS)
fuzz: fuzz-build
	@printf '%s\n' $(filter-out script,$(FUZZ_TARGETS)) | xargs -P $(words $(FUZZ_TARGETS)) -I{} \
	  tests/fuzz/run.sh $(FUZZ_BUILD) {} $(FUZZ_SECONDS) & \
	RUNS=$(FUZZ_SCRIPT_RUNS) tests/fuzz/run.sh $(FUZZ_BUILD) script $(FUZZ_SECONDS); \
	script=$$?; wait $$!; others=$$?; [ $$script -eq 0 ] && [ $$others -eq 0 ]

# the start-up benchmark times commands with hyperfine and /usr/bin/time
BENCH_PACKAGES := hyperfine time

bench: build
	$(call install_missing,$(BENCH_PACKAGES))
	tests/bench/startup.sh $(ADAM)
	$(BUILD)/tests/bench_sim
	$(BUILD)/tests/bench_render
	$(BUILD)/tests/bench_video_memory
	$(BUILD)/tests/bench_export
	$(BUILD)/tests/bench_verification

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD)
