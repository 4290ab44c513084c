# A GitHub Actions workflow for a repository of case files: build vibreport
# on Debian 12, run every case with --strict (a drifting model fails the
# job) and --junit (each reference value and check shown as a test), and
# keep the reports, figures and results as artifacts.  GitLab: the same
# commands, with `artifacts: reports: junit: out/junit.xml`.
name: vibration
on: [push, pull_request]
jobs:
  cases:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates make
      - uses: actions/checkout@v4
      - run: make                        # installs the Debian packages, builds, writes the paper case
      - run: build/vibreport --strict --junit out/junit.xml -o out cases/*.yaml
      - uses: mikepenz/action-junit-report@v4
        if: always()
        with: {report_paths: out/junit.xml}
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: vibreport
          path: |
            out/**/report.pdf
            out/**/figures/
            out/**/results.json
            out/junit.xml
