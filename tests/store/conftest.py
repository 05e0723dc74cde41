"""Fixtures of the store tests; ``store_url`` (both databases) comes from tests/conftest.py."""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
# --import-mode=importlib keeps test folders off sys.path; the helper module (records) is
# imported by the tests and by the child processes they start.
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))
