# The docs site: `mkdocs build --strict` (tests/test_docs.py runs it; no network needed).
site_name: linefollow-sim
site_description: A 2D physics simulator of differential-drive line-maze robots
docs_dir: docs
site_dir: site
theme:
  name: readthedocs
  navigation_depth: 3
  highlightjs: false  # no script fetched when the site is viewed: it works offline
use_directory_urls: false
strict: true
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
extra_css:
  - css/extra.css
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
nav:
  - Home: index.md
  - Writing a firmware:
      - The firmware contract: firmware.md
      - "The wire protocol: a firmware in its own process": protocol.md
      - Firmware in C and Arduino-style C++: clients.md
      - Python API: python-api.md
      - "A Gymnasium environment: LineFollow-v0": gym.md
  - Running:
      - "A mission: linefollow-sim run": running.md
      - The report: report.md
      - File formats: formats.md
      - Renders, telemetry, batch runs: renders.md
      - Viewer: viewer.md
      - "Limits on input, rerun's checks, batch caps": hardening.md
  - The paper:
      - The paper and how we read it: paper.md
      - "Section III/IV: mapping": mapping.md
      - "Section V: distance": section-v.md
  - Tracks and races: tracks-and-races.md
  - "Line-follower contests: the follow mode": contest.md
  - "Bringing a track: import and export": import.md
  - Imperfect floors and robots: imperfections.md
  - "Robustness: noise and spread": robustness.md
  - The robot on hardware: hardware.md
  - Physics and its sources: physics.md
  - Performance: performance.md
  - Layout: layout.md
