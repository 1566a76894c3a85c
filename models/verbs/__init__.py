"""Built-in verb families: go, follow, meet, avoid, bring, wait, stop, return (``@verb``).

These are simple geometric log-scores that stand in until the learned verb models
(naive Bayes / logistic regression over the Table 2 features) replace them behind the
same registry names. Each takes the figure's and landmark's state sequences, history
first, and returns one log-score per path pair.
"""

from factorgraph_nl.models.verbs import avoid, bring, follow, go, meet, returning, stop, wait

__all__ = ["avoid", "bring", "follow", "go", "meet", "returning", "stop", "wait"]
