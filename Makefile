# Thin front door: install what is missing, configure, build, run the paper case.
#   make        -> build/ and the paper case's report in out/lathe-paper/
#   make test   -> the whole test suite (meson test)
BUILD  ?= build
# Build and test dependencies (Debian 12 package names).
PKGS   := gcc libc6-dev make meson ninja-build pkg-config \
          liblapacke-dev libblas-dev libyaml-dev libcairo2-dev libpango1.0-dev \
          fonts-dejavu-core poppler-utils librsvg2-bin
VIBREPORT := $(BUILD)/vibreport

.PHONY: all deps build test report clean
all: build report

deps:
	@missing=""; for p in $(PKGS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing >/dev/null || exit 1; \
	  else \
	    echo "missing packages; run as root:"; \
	    echo "  apt-get install -y$$missing"; exit 1; \
	  fi; \
	fi

$(BUILD)/build.ninja: | deps
	meson setup $(BUILD)

build: deps $(BUILD)/build.ninja
	ninja -C $(BUILD)

report: build
	$(VIBREPORT) -o out/lathe-paper cases/lathe-paper.yaml

# The last line is the plain "N passed, N failed" summary that CI reads.
test: build
	@meson test -C $(BUILD) --print-errorlogs > $(BUILD)/test-output.txt 2>&1; rc=$$?; \
	cat $(BUILD)/test-output.txt; \
	awk '/^Ok:/{ok=$$2} /^Fail:/{f=$$2} /^Timeout:/{t=$$2} END{print "meson test: " ok+0 " passed, " f+t " failed"}' $(BUILD)/test-output.txt; \
	exit $$rc

clean:
	rm -rf $(BUILD)
