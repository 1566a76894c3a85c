"""The shipped CRF model: its file, its JSON sidecar, checksum checks and a cached tagger.

CRFsuite writes its own binary format (never a pickle). The sidecar
``sdc_crf.json`` beside ``sdc_crf.crfsuite`` holds the schema version, the model's
SHA-256, the feature version and training metadata; both are checked on load.
"""

from __future__ import annotations

import hashlib
import json
import threading
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

from factorgraph_nl.errors import ModelFileError
from factorgraph_nl.language.features import FEATURE_VERSION, feature_fingerprint

__all__ = [
    "MODEL_NAME",
    "SIDECAR_SCHEMA",
    "Tagger",
    "default_model_dir",
    "load_tagger",
    "sha256_of",
]

MODEL_NAME = "sdc_crf.crfsuite"
SIDECAR_NAME = "sdc_crf.json"
SIDECAR_SCHEMA = "factorgraph_nl/sdc-crf@1"
_FIX = "run fgnl train --only language"


def default_model_dir() -> Path:
    """The folder of the shipped corpus and model (``factorgraph_nl/data/language``).

    Examples
    --------
    >>> (default_model_dir() / "README.md").exists()
    True
    """
    return Path(str(resources.files("factorgraph_nl") / "data" / "language"))


def sha256_of(path: Path) -> str:
    """SHA-256 of a file, hex.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "x"
    >>> _ = p.write_bytes(b"abc")
    >>> sha256_of(p)[:12]
    'ba7816bf8f01'
    """
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@dataclass(frozen=True)
class Tagger:
    """A loaded CRF and its sidecar metadata; :meth:`tag` labels feature sequences.

    Examples
    --------
    >>> from factorgraph_nl.language.features import command_features
    >>> from factorgraph_nl.language.tokens import tokenise
    >>> load_tagger().tag(command_features(tokenise("go to the kitchen")))
    ['B-V', 'B-R', 'B-L', 'I-L']
    """

    path: Path
    metadata: dict[str, Any]
    _crf: Any

    def tag(self, features: list[list[str]]) -> list[str]:
        """The most likely BIO tag of every token.

        Examples
        --------
        >>> from factorgraph_nl.language.features import command_features
        >>> from factorgraph_nl.language.tokens import tokenise
        >>> load_tagger().tag(command_features(tokenise("walk past the lounge")))
        ['B-V', 'B-R', 'B-L', 'I-L']
        >>> load_tagger().tag([])
        []
        """
        if not features:
            return []
        with _LOCK:  # a pycrfsuite Tagger is not safe to share between threads
            return list(self._crf.tag(features))

    @property
    def vocabulary(self) -> frozenset[str]:
        """Lower-case words seen in training (used to say which words were not understood).

        Examples
        --------
        >>> words = load_tagger().vocabulary
        >>> "kitchen" in words, "Kitchen" in words, "xyzzy" in words
        (True, False, False)
        """
        return frozenset(self.metadata.get("vocabulary", ()))


_LOCK = threading.Lock()


def load_tagger(model_dir: str | Path | None = None) -> Tagger:
    """Load (once, then from cache) the CRF in ``model_dir`` after checking its sidecar.

    Raises
    ------
    ModelFileError
        When the model or its sidecar is missing, of another schema or feature version,
        or its checksum does not match.

    Examples
    --------
    >>> load_tagger() is load_tagger()
    True
    >>> load_tagger("/nonexistent")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.ModelFileError: language model file missing '...'; fix: ...
    """
    folder = Path(model_dir) if model_dir is not None else default_model_dir()
    return _load_cached(str(folder.resolve()))


@lru_cache(maxsize=8)
def _load_cached(folder: str) -> Tagger:
    import pycrfsuite

    model = Path(folder) / MODEL_NAME
    sidecar = Path(folder) / SIDECAR_NAME
    for path in (model, sidecar):
        if not path.is_file():
            raise ModelFileError("language model file missing", value=str(path), fix=_FIX)
    try:
        metadata = json.loads(sidecar.read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:
        raise ModelFileError(
            f"unreadable language model sidecar ({type(err).__name__})",
            value=str(sidecar),
            fix=_FIX,
        ) from None
    if not isinstance(metadata, dict) or metadata.get("schema") != SIDECAR_SCHEMA:
        raise ModelFileError(
            "language model sidecar has the wrong schema",
            value=str(sidecar),
            choices=[SIDECAR_SCHEMA],
            fix=_FIX,
        )
    if metadata.get("feature_version") != FEATURE_VERSION:
        raise ModelFileError(
            f"language model was trained on feature version {metadata.get('feature_version')}"
            f" but this code computes version {FEATURE_VERSION}",
            value=str(model),
            fix=_FIX,
        )
    if metadata.get("feature_fingerprint") != feature_fingerprint():
        raise ModelFileError(
            "language model was trained with other lexicons than this code has",
            value=str(model),
            fix=_FIX,
        )
    if sha256_of(model) != metadata.get("sha256"):
        raise ModelFileError(
            "language model checksum does not match its sidecar (corrupt or replaced file)",
            value=str(model),
            fix=_FIX,
        )
    crf = pycrfsuite.Tagger()
    try:
        crf.open(str(model))
    except (OSError, ValueError) as err:
        raise ModelFileError(
            f"language model cannot be opened ({err})", value=str(model), fix=_FIX
        ) from None
    return Tagger(path=model, metadata=metadata, _crf=crf)
