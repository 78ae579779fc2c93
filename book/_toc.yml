# Chapters follow the paper.  `python -m cvbvs.report assemble` drops the pages of studies the
# configuration does not have (and adds a generated page for a parameter the paper does not sweep).
format: jb-book
root: intro
parts:
  - caption: The model
    numbered: true
    chapters:
      - file: model
      - file: parameters
      - file: convergence
  - caption: Parameter studies
    numbered: true
    chapters:
      - file: studies/kbN
      - file: studies/mu
      - file: studies/fp
      - file: studies/dx
  - caption: Beyond the paper
    numbered: true
    chapters:
      - file: dynamics
      - file: orbits
  - caption: Comparison with the paper
    numbered: true
    chapters:
      - file: claims
      - file: notes
      - file: rerun
