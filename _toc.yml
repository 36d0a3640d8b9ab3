# Table of contents (Jupyter Book 1.x, sphinx-external-toc)
format: jb-book
root: book/intro
parts:
  - caption: Front matter
    chapters:
      - file: book/nomenclature
  - caption: Back matter
    chapters:
      - file: book/bibliography
