"""The answer a checker gives: right or not, a message in the student's words, and a hint.

A checker never raises on a student's answer: an answer it cannot read is an
:class:`Unreadable` inside the checker, and :func:`never_raise` turns anything unexpected into
a red :class:`Feedback` that says what to give instead (never the text of a Python exception).

>>> print(wrong("Row 2 is wrong", "check its sign"))
Not yet. Row 2 is wrong. Hint: check its sign.
"""

from __future__ import annotations

import functools
import html
from dataclasses import dataclass, field

NO_ANSWER = "No answer yet"


@dataclass
class Feedback:
    """The answer of a checker: right or not, a message, a hint and optional details.

    ``bool(feedback)`` is True when the answer is right, so a test or a grading script can
    write ``assert check_number(x, 3.2)``.

    >>> fb = Feedback(False, "Row 2 is wrong.", "check its sign")
    >>> str(fb)
    'Not yet. Row 2 is wrong. Hint: check its sign.'
    >>> bool(fb)
    False
    """

    correct: bool
    message: str
    hint: str = ""
    details: list[str] = field(default_factory=list)
    pending: bool = False  # no answer given yet (None): shown in a neutral colour

    def __bool__(self) -> bool:
        return bool(self.correct)

    @property
    def headline(self) -> str:
        if self.correct:
            return "Right."
        return "Your turn." if self.pending else "Not yet."

    def __str__(self) -> str:
        text = f"{self.headline} {self.message}"
        if self.hint:
            text += f" Hint: {_sentence(self.hint)}"
        for d in self.details:
            text += f"\n  - {d}"
        return text

    def __repr__(self) -> str:
        return str(self)

    def _repr_html_(self) -> str:
        if self.correct:
            colour, background, mark = "#2e7d32", "#e8f5e9", "&#10004;"
        elif self.pending:
            colour, background, mark = "#5c6bc0", "#eef0fb", "&#9998;"
        else:
            colour, background, mark = "#c62828", "#ffebee", "&#10008;"
        body = f"<strong>{mark} {self.headline}</strong> {html.escape(self.message)}"
        if self.hint:
            body += f" <em>Hint:</em> {html.escape(_sentence(self.hint))}"
        if self.details:
            body += "<ul style='margin:.3em 0 0 0'>" + "".join(
                f"<li>{html.escape(d)}</li>" for d in self.details) + "</ul>"
        state = "right" if self.correct else ("pending" if self.pending else "wrong")
        return (
            f"<div class='bgt-feedback bgt-feedback-{state}' style='border-left:6px solid "
            f"{colour};background:{background};color:#1b1b1b;padding:.5em .9em;margin:.4em 0;"
            f"border-radius:4px'>{body}</div>"
        )


def article(word: str) -> str:
    """'an int', 'a list'."""
    return ("an " if word[:1].lower() in "aeiou" else "a ") + word


def _sentence(text: str) -> str:
    text = text.strip()
    return text if not text or text[-1] in ".!?" else text + "."


def right(message: str, details: list[str] | None = None) -> Feedback:
    """A green Feedback."""
    return Feedback(True, _sentence(message), "", details or [])


def wrong(message: str, hint: str = "", details: list[str] | None = None,
          pending: bool = False) -> Feedback:
    """A red Feedback (or a neutral one, ``pending``, when no answer was given yet)."""
    return Feedback(False, _sentence(message), hint, details or [], pending)


class Unreadable(Exception):
    """An answer that cannot be read; the message says what to give instead."""

    def __init__(self, message: str, hint: str = "", pending: bool = False):
        super().__init__(message)
        self.message, self.hint, self.pending = message, hint, pending

    def feedback(self) -> Feedback:
        return wrong(self.message[0].upper() + self.message[1:], self.hint,
                     pending=self.pending)


def never_raise(checker):
    """Turn an unreadable answer, or any unexpected exception, into a red Feedback."""

    @functools.wraps(checker)
    def wrapper(*args, **kwargs):
        try:
            return checker(*args, **kwargs)
        except Unreadable as unreadable:
            return unreadable.feedback()
        except Exception:  # a checker must not show a student a traceback
            return wrong("The checker could not read this answer or the exercise's key",
                         "compare the form of your answer with the example in the exercise; "
                         "if it matches, tell your teacher")

    return wrapper
