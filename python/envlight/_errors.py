"""The exceptions of envlight: the library's one error type (core/include/envlight/core/error.h).

Each carries the message the command line prints after "envlight: error: ", its kind
("usage", "input" or "runtime") and its subject (a file, an argument, or "").
"""


class Error(Exception):
    """Anything envlight reports; kind "runtime" when raised as this class itself."""

    def __init__(self, message, kind="runtime", subject=""):
        super().__init__(message)
        self.kind = kind
        self.subject = subject


class UsageError(Error, ValueError):
    """An argument out of range or of the wrong shape: the call must change."""


class InputError(Error, ValueError):
    """A file that cannot be read or is invalid: the data must change."""
