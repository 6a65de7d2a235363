# Table of contents. Each chapter is a MyST Markdown notebook executed at build time.
format: jb-book
root: intro
parts:
  - caption: Foundations
    numbered: true       # chapters 1, 2, …; exercises and figures are numbered per chapter
    chapters:
      - file: ch01_using_this_book
      - file: ch02_frames_and_notation
      - file: ch03_rotations_2d
  - caption: Rigid bodies in space and the ship with a crane
    numbered: true
    chapters:
      - file: ch09_rigid_body
      - file: ch10_heavy_top
  - caption: The thesis's results, and beyond
    numbered: true
    chapters:
      - file: ch14_generated_code
  - caption: Exercises
    chapters:
      - file: ch15_exercise_bank
