"""Progress of slow steps (mfm_sym.progress): silent below the delay, one line when a step starts to
take long and one when it ends, silenced by MFM_PROGRESS=0; nested steps report once."""

import time

from mfm_sym import progress


def test_slow_step_is_reported_on_stderr(monkeypatch, capsys):
    monkeypatch.setattr(progress, "DELAY", 0.02)
    with progress.stage("lambdify M*"):
        with progress.stage("inner"):
            time.sleep(0.15)
    err = capsys.readouterr().err.splitlines()
    assert err[0] == "mfm: lambdify M* …"
    assert err[1].startswith("mfm: lambdify M* — done in ") and len(err) == 2


def test_quick_steps_and_silenced_progress_say_nothing(monkeypatch, capsys):
    monkeypatch.setattr(progress, "DELAY", 0.05)
    with progress.stage("quick"):
        pass
    monkeypatch.setenv("MFM_PROGRESS", "0")
    with progress.stage("slow but silenced"):
        time.sleep(0.1)
    assert capsys.readouterr().err == ""


def test_without_threads_a_step_runs_unreported(monkeypatch, capsys):
    """Python in WebAssembly (the book's live cells) cannot start a thread: the step still runs."""
    def refuse(self):
        raise RuntimeError("can't start new thread")

    monkeypatch.setattr(progress.threading.Timer, "start", refuse)
    monkeypatch.setattr(progress, "DELAY", 0.0)
    ran = []
    with progress.stage("symbolic kinematics"):
        ran.append(1)
    assert ran == [1] and capsys.readouterr().err == ""
