"""For the classroom: exercise checkers, the example graphs and the chapters' helpers."""

from . import examples, exercises

__all__ = ["examples", "exercises"]
