site_name: fogwind
site_description: Automated fiber-optic-gyroscope coil winding, on a physical digital twin
repo_name: fogwind
docs_dir: docs
site_dir: build/site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.arithmatex:
      generic: true
# every link and #anchor must resolve (with strict: true, a broken one fails the build)
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
