# Adam: the two set-up commands are `make demo` and `make test`. Both install the Debian
# packages that are missing, configure CMake (Release, in build/) and build first.

BUILD   ?= build
JOBS    ?= $(shell nproc)
ADAM    := $(BUILD)/adam

# Debian packages needed to build and run; the tests need a few more
PACKAGES      := cmake make g++ pkg-config libeigen3-dev libcli11-dev libtomlplusplus-dev \
                 nlohmann-json3-dev libode-dev libosmesa6-dev libopencv-dev libpng-dev ffmpeg \
                 libkainjow-mustache-dev libgtest-dev libbenchmark-dev
TEST_PACKAGES := $(PACKAGES) chromium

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

.PHONY: all deps test-deps build demo test bench clean

all: build

deps:
	$(call install_missing,$(PACKAGES))

test-deps:
	$(call install_missing,$(TEST_PACKAGES))

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DADAM_WARNINGS_AS_ERRORS=ON
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@for f in examples/*.adam; do $(ADAM) check $$f || exit 1; done
	@for f in examples/*.adam; do echo "== adam fmt $$f"; $(ADAM) fmt $$f || exit 1; done

test: test-deps build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/tests/bench_sim

clean:
	rm -rf $(BUILD)
