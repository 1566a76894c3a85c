"""Factor families: features (Table 2), verbs, relations, landmarks, figures and the prior.

Installed as ``factorgraph_nl.models``; always import it that way.
"""
