"""Inference backends over one GroundingGraph: enumeration, beam search, max-product, pgmpy.

Installed as ``factorgraph_nl.inference``; always import it that way.
"""
