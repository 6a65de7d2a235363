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
  - caption: Dynamics in the plane
    numbered: true
    chapters:
      - file: ch04_pendulum
      - file: ch05_planar_multibody
        sections:
          - file: ch05a_normal_modes
  - caption: Rotations, chains and variations in space
    numbered: true
    chapters:
      - file: ch06_rotations_3d
      - file: ch07_se3_chains
      - file: ch08_variations_hamilton
  - caption: Rigid bodies in space and the ship with a crane
    numbered: true
    chapters:
      - file: ch09_rigid_body
      - file: ch10_heavy_top
      - file: ch11_ship_crane
  - caption: The thesis's results, and beyond
    numbered: true
    chapters:
      - file: ch12_thesis_simplified_model
      - file: ch13_beyond_the_thesis
        sections:
          - file: ch13a_bearing_loads_and_payload
          - file: ch13b_least_roll_slew
          - file: ch13c_coupled_ship_modes
  - caption: Generated code and robots
    numbered: true
    chapters:
      - file: ch14_generated_code
      - file: ch15_robots_from_urdf
  - caption: Exercises
    numbered: true
    chapters:
      - file: ch16_exercise_bank
  - caption: Projects
    chapters:
      - file: projects
  - caption: Reference
    chapters:
      - file: glossary
      - file: references
      - file: contributing
      - file: api_reference
