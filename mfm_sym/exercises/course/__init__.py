"""The course workflow around the checker, one module per step (as nbgrader's converters):

* :mod:`.inputs`: set files, rosters, the manifest;
* :mod:`.sheets`: ``generate`` (one variant per student: sheets, keys, manifest);
* :mod:`.selfcheck`: the sheet's syntax-only self-check cell;
* :mod:`.submissions`: read submitted notebooks without running them, match files to students;
* :mod:`.gradebook`: the SQLite gradebook: grade, regrade, override, the queue;
* :mod:`.feedback`: per-student feedback (Markdown and HTML);
* :mod:`.exports`: Canvas and Moodle CSV, per-part and totals CSV;
* :mod:`.graders`: nbgrader's gradebook and otter-grader.

Each step reads and writes files or the gradebook, so each can be run again on its own.
"""
