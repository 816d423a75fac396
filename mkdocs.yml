site_name: vehdyn
site_description: Road-vehicle dynamics in Python - tires, handling, ride, a 14-dof full vehicle
docs_dir: docs
site_dir: site
strict: true
use_directory_urls: false
theme:
  name: mkdocs
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - Conventions: conventions.md
  - User guide:
      - Tires: guide/tires.md
      - Handling: guide/handling.md
      - Roll and load transfer: guide/roll.md
      - Articulated vehicles: articulated.md
      - Ride and comfort: guide/ride.md
      - Suspension design: suspension.md
      - Longitudinal performance: performance.md
      - Full vehicle: guide/full-vehicle.md
      - "The 14-dof model: equations and checks": full-vehicle-model.md
      - Standard tests: guide/standard-tests.md
      - The AFS study: afs-study.md
      - Sweeps: sweep.md
      - Reliability: reliability.md
      - Results and export: results.md
      - Command line: cli.md
      - Examples: examples.md
  - API reference:
      - api/index.md
      - api/units.md
      - api/params.md
      - api/tires.md
      - api/handling.md
      - api/roll.md
      - api/ride.md
      - api/articulated.md
      - api/road.md
      - api/comfort.md
      - api/suspension.md
      - api/full_vehicle.md
      - api/control.md
      - api/maneuvers.md
      - api/performance.md
      - api/sim.md
      - api/study.md
      - api/sweep.md
      - api/scenarios.md
      - api/plots.md
      - api/report.md
      - api/cli.md
extra_javascript:
  - js/check-images.js
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_submodules: false
            members_order: source
            filters: ["!^_"]
            heading_level: 2
            merge_init_into_class: true
            docstring_options:
              warn_unknown_params: false
              warn_missing_types: false
hooks:
  - docs/_hooks.py
