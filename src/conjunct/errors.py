"""Exceptions of the public contract.

``InputError`` is raised for bad input and names the parameter, the value and
the expected unit or range. ``ConvergenceError`` is raised when a solver does
not converge; it is never hidden.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable

__all__ = ["InputError", "ConvergenceError", "did_you_mean"]


class InputError(ValueError):
    """Bad input: names the parameter, the value and what was expected.

    A subclass of `ValueError`; the command line prints its message on one line and exits with status 2.

    Parameters
    ----------
    parameter : str
        The parameter or case key, e.g. ``"ring.crown_height"``.
    value : object
        The value given, as given (with its unit when it was a string).
    expected : str
        What was expected, with its unit or range, e.g. ``"a length (m)"``.
    hint : str
        Appended in parentheses, e.g. a "did you mean" suggestion.
    """

    def __init__(self, parameter: str, value: object, expected: str, hint: str = ""):
        self.parameter = parameter
        self.value = value
        self.expected = expected
        msg = f"{parameter} = {value!r}: expected {expected}"
        if hint:
            msg += f" ({hint})"
        super().__init__(msg)


class ConvergenceError(RuntimeError):
    """A solver did not reach its tolerance; the message says which and how far."""


def did_you_mean(name: str, choices: Iterable[str]) -> str:
    """Return a ``did you mean 'x'?`` hint, or an empty string."""
    close = difflib.get_close_matches(name, list(choices), n=1, cutoff=0.6)
    return f"did you mean {close[0]!r}?" if close else ""
