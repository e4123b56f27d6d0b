"""User-facing errors: the CLI prints these as one line and exits non-zero, without a traceback."""


class UserError(Exception):
    """A mistake in the user's input (file, option, scenario). The message says what and where."""


class DataFormatError(UserError):
    """A data file that does not follow the processed format; the message names file and line."""


class Terminated(KeyboardInterrupt):
    """SIGTERM (``timeout``, containers, batch schedulers): handled like Ctrl-C, exit code 143."""

    exit_code = 143
