site_name: rotorlab
site_description: Open rotorcraft aeromechanics analysis in Python
docs_dir: docs
strict: true
theme:
  name: mkdocs
  navigation_depth: 3
markdown_extensions:
  - toc:
      permalink: true
  - admonition
  - tables
  - fenced_code
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
hooks:
  - scripts/docs_hooks.py
plugins:
  - autorefs
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            members_order: source
            filters: ["!^_"]
nav:
  - Home: index.md
  - Tutorial: tutorial.md
  - How-to per command: commands.md
  - JSON output: json-output.md
  - Theory and verification:
      - Blade structure: structure.md
      - Forward flight: forward-flight.md
      - Unsteady aerodynamics: aerodynamics.md
      - Stability: stability.md
      - Free vortex wake: freewake.md
      - Smart device: smart-device.md
      - Studies: study.md
      - Design sweeps: sweeps.md
      - Validation: validation.md
      - Bundled rotors: bundled-rotors.md
      - Rotor file format: definition-format.md
      - Conventions: conventions.md
      - Reliability: reliability.md
  - API reference:
      - Definitions: api/definition.md
      - Analyses: api/analyses.md
      - Model and conventions: api/model.md
      - Results and reports: api/results.md
