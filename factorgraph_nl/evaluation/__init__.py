"""The evaluation of the paper's Sec. 7: see :mod:`factorgraph_nl.evaluate` (the facade)."""
