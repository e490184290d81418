"""Fuzzed files: the example graphs mutated (values, keys, types, strings) must each read as a
valid graph that survives save and load, or end in the package's own error, within 2 s.

The long run (10,000 files) is ``tools/fuzz_format.py --n 10000``.
"""

from __future__ import annotations

from hostile.mutations import mutated_documents, outcome
from hypothesis import HealthCheck, given, settings

LIMIT = 2.0  # seconds per case


@settings(max_examples=300, deadline=None, database=None,
          suppress_health_check=list(HealthCheck))
@given(doc=mutated_documents())
def test_mutated_documents_read_as_graphs_or_end_in_package_errors(doc, tmp_path_factory):
    kind, seconds, cpu, why = outcome(doc, tmp_path_factory.mktemp("fuzz", numbered=True))
    assert kind in ("graph", "error"), why
    assert cpu < LIMIT, f"{cpu:.1f} s of CPU time"  # the clock also counts other jobs' time
