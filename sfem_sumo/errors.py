"""User-facing errors: the CLI prints these as one line and exits non-zero, without a traceback."""

from __future__ import annotations


class UserError(Exception):
    """A mistake in the user's input (file, option, scenario). The message says what and where."""


class DataFormatError(UserError):
    """A data file that does not follow the processed format; the message names file and line."""


class Terminated(KeyboardInterrupt):
    """A terminating signal other than SIGINT, handled like Ctrl-C: SIGTERM (``timeout``, containers,
    batch schedulers), SIGHUP (the terminal or ssh session went away), SIGQUIT (Ctrl-\\).
    The command exits ``128 + signum`` (143, 129, 131)."""

    def __init__(self, signum: int = 15):
        super().__init__(signum)
        self.signum = int(signum)

    @property
    def exit_code(self) -> int:
        return 128 + self.signum

    @property
    def signal_name(self) -> str:
        import signal

        return signal.Signals(self.signum).name


class WriteError(UserError):
    """A file could not be written (``cannot write PATH: reason``); see :mod:`sfem_sumo.io`."""


def size_text(n: int) -> str:
    """Bytes as a short size (``12 KiB``, ``3.4 MiB``, ``1.25 GiB``)."""
    if n < 2**10:
        return f"{n} bytes"
    if n < 2**20:
        return f"{n / 2**10:.0f} KiB"
    return f"{n / 2**20:.1f} MiB" if n < 2**30 else f"{n / 2**30:.2f} GiB"


class DiskFull(WriteError):
    """The disk (or quota) of ``folder`` is full: one line naming the folder, what is free and, by
    :meth:`explained`, the space needed and what to run."""

    def __init__(self, folder, free: int | None = None, writing: str | None = None, advice: str | None = None):
        self.folder, self.free, self.writing, self.advice = folder, free, writing, advice
        text = f"{folder}: disk full" + (f" while writing {writing}" if writing else "")
        if free is not None:
            text += f" ({size_text(free)} free)"
        super().__init__(text + (f"; {advice}" if advice else ""))

    def __reduce__(self):  # pickled as its fields (a run's writer may live in another process)
        return DiskFull, (self.folder, self.free, self.writing, self.advice)

    def explained(self, advice: str, folder=None, writing: str | None = None) -> DiskFull:
        """The same error with what to do (and the run folder and file, where the caller knows them better)."""
        return DiskFull(folder or self.folder, self.free, writing or self.writing, advice)
