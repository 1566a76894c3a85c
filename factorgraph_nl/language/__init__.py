"""SDC extraction: a CRF chunker over tokens plus deterministic segmentation (Sec. 3).

    >>> from factorgraph_nl.language import parse_command
    >>> [s.to_json() for s in parse_command("Go to the restroom").sdcs]
    [{'figure': 'you', 'verb': 'go', 'relation': 'to', 'landmark': 'the restroom'}]

See docs/language.md for the corpus, the conversion of HuRIC, and held-out accuracy.
"""

from __future__ import annotations

from factorgraph_nl.language.parser import MAX_COMMAND_CHARS, ParseResult, parse_command

__all__ = ["MAX_COMMAND_CHARS", "ParseResult", "parse_command"]
