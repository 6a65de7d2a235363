# Jupyter Book 1.x configuration of the mfm_sym textbook companion.
#
# The book must build and read fully offline:
#   * MathJax 3 is served from mfm_sym/vendor/mathjax (book/build.py adds it to html_static_path;
#     see scripts/vendor_mathjax.sh), never a CDN;
#   * launch buttons, thebe, comments, analytics and widget scripts are all off;
#   * do NOT create a folder named `_static` here: Jupyter Book 1 injects every .js/.css file
#     found under it into every page.
# Build:  python book/build.py            (whole book, warnings are errors)
#         python book/build.py --only ch03_rotations_2d   (execute one chapter only)

title: "Moving Frame Method with mfm_sym"
author: The mfm_sym authors
copyright: "2025"
logo: ""
only_build_toc_files: true
exclude_patterns: [vendor, live, "*.py", README.md]

execute:
  execute_notebooks: cache   # the cache lives in <output>/_build/.jupyter_cache
  timeout: 120               # seconds per cell
  allow_errors: false
  raise_on_error: true
  stderr_output: warn        # anything a cell prints to stderr is a build warning
  run_in_temp: false         # cells run in book/, so `import notation` finds book/notation.py

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - deflist
    - dollarmath
    - substitution
  myst_url_schemes: [mailto, http, https]

html:
  favicon: ""
  use_edit_page_button: false
  use_repository_button: false
  use_issues_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true
  extra_footer: ""
  baseurl: ""
  comments:
    hypothesis: false
    utterances: false

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  colab_url: ""
  deepnote_url: ""
  thebe: false

repository:
  url: ""
  path_to_book: book
  branch: main

latex:
  latex_engine: xelatex

sphinx:
  config:
    html_context:
      default_mode: auto     # without it the theme logs "invalid theme mode" on a first visit
    # Jupyter Book's default list without sphinx_thebe (it writes a CDN address into every
    # page) and intersphinx (no inventories from the network), plus sphinx_exercise.
    # sphinx_comments stays: with comments off (above) it adds nothing to a page.
    extensions:
      - sphinx_togglebutton
      - sphinx_copybutton
      - myst_nb
      - jupyter_book
      - sphinx_comments
      - sphinx_external_toc
      - sphinx_design
      - sphinx_book_theme
      - sphinx_exercise
      - sphinxcontrib.bibtex   # {cite} roles; the works are in references.bib
      - sphinx.ext.autodoc   # the API reference (api_reference.md), from the installed package's docstrings
    bibtex_bibfiles: [references.bib]
    bibtex_reference_style: author_year
    html_static_path: [vendor]
    # Live cells ("Live cells" in book/README.md): book/build.py copies live.js, the
    # worker, Pyodide and the wheels into _static/live/ after Sphinx has written the pages.
    html_js_files: [[live/live.js, {defer: defer}]]
    html_css_files: [mfm_book.css, live/live.css]   # book/vendor/mfm_book.css: outputs wrap, tables fit
    mathjax_path: mathjax/tex-chtml-full.js   # relative to _static/
    nb_ipywidgets_js: {}                     # no require.js / widget manager from a CDN
    nb_merge_streams: true
    html_show_sphinx: false
    language: en
    # API reference: signatures without type hints (the docstrings state shapes and types); references
    # to other libraries and to modules the reference leaves out are plain text (no intersphinx offline)
    autodoc_typehints: none
    autodoc_member_order: bysource
    nitpick_ignore_regex:
      - ["py:.*", '(numpy|scipy|sympy|matplotlib|ctypes|pathlib|typing)(\..*)?']
      - ["py:.*", 'mfm_sym\.(progress|hydrostatics|thesis|printing|lie)(\..*)?']
      - ["py:.*", '(Model|Revolute|Prismatic|Free|NumericBackend|DerivedModel|NUMERIC_TOLERANCE)(\..*)?']
      - ["py:.*", 'mfm_sym\.(DerivedModel\.compile|numeric\.CompiledModel|exercises\.bank\.Exercise)']
