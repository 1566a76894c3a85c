"""Sub-commands of ``fgnl``, one module each; see ``factorgraph_nl.cli.COMMANDS``."""
