# Thin front door: install what is missing, configure, build, run the paper case.
#   make        -> build/ and the paper case's report in out/lathe-paper/
#   make test   -> the whole test suite (meson test)
BUILD  ?= build
# Build and test dependencies (Debian 12 package names).
PKGS   := gcc libc6-dev make meson ninja-build pkg-config \
          liblapacke-dev libblas-dev libopenblas-dev libopenblas-serial-dev libgfortran-12-dev libyaml-dev libcairo2-dev libpango1.0-dev libudunits2-dev \
          fonts-dejavu-core poppler-utils librsvg2-bin groff-base python3-jsonschema python3-yaml
VIBREPORT := $(BUILD)/vibreport

.PHONY: all deps build test report clean fuzz install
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

# make install [PREFIX=/usr/local] [DESTDIR=staging]: meson install of build/
# set to that prefix (the installed binary finds its templates from there).
PREFIX ?= /usr/local
install: build
	meson configure $(BUILD) -Dprefix="$(PREFIX)" >/dev/null
	ninja -C $(BUILD)
	meson install -C $(BUILD) --no-rebuild $(if $(DESTDIR),--destdir "$(DESTDIR)")

# The suite runs twice: on the normal build, and on a second build with
# AddressSanitizer + UndefinedBehaviorSanitizer (leak checking on). The last
# line is the plain "N passed, N failed" summary that CI reads.
ASAN := build-asan
test: build
	@[ -f $(ASAN)/build.ninja ] || meson setup $(ASAN) -Db_sanitize=address,undefined >/dev/null
	@ninja -C $(ASAN) >/dev/null
	@rc=0; for b in $(BUILD) $(ASAN); do \
	  echo "== meson test -C $$b"; \
	  meson test -C $$b --print-errorlogs > $$b/test-output.txt 2>&1 || rc=1; \
	  cat $$b/test-output.txt; \
	done; \
	awk '/^Ok:/{ok+=$$2} /^Fail:/{f+=$$2} /^Timeout:/{f+=$$2} END{print "meson test (plain + sanitizers): " ok+0 " passed, " f+0 " failed"}' \
	  $(BUILD)/test-output.txt $(ASAN)/test-output.txt; \
	exit $$rc

# Fuzzing: make fuzz SECONDS=N (clang's libFuzzer with ASan+UBSan). The seed
# corpus is every shipped and every bad case; findings land in build-fuzz/.
SECONDS ?= 60
FUZZ := build-fuzz
fuzz: deps
	@command -v clang >/dev/null || { echo "fuzzing needs clang: apt-get install clang"; exit 1; }
	[ -f $(FUZZ)/build.ninja ] || CC=clang meson setup $(FUZZ) -Dfuzz=true -Db_sanitize=address,undefined -Db_lundef=false
	ninja -C $(FUZZ) fuzz-case
	mkdir -p $(FUZZ)/corpus $(FUZZ)/seeds && cp cases/*.yaml tests/bad/*.yaml tests/data/*.yaml tests/data/keys/*.yaml $(FUZZ)/seeds/
	for f in tests/bad/*.mtx tests/data/mtx/*.mtx; do { printf '\001'; cat "$$f"; } >$(FUZZ)/seeds/mtx-$$(basename $$f); done
	for f in templates/*.yaml; do { printf '\002'; cat "$$f"; } >$(FUZZ)/seeds/template-$$(basename $$f); done
	cd $(FUZZ) && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  ./fuzz-case -max_total_time=$(SECONDS) -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
	  -print_final_stats=1 corpus seeds

clean:
	rm -rf $(BUILD) $(ASAN) $(FUZZ)
