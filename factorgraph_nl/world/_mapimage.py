"""Read a map image and turn its pixels into occupancy values the way ROS map_server does.

map_server (ROS 1, ``image_loader.cpp``) averages the colour channels of each pixel, applies
``negate``, and then, in the default *trinary* mode, maps ``occ = (255 - average) / 255`` to
occupied (``occ > occupied_thresh``), free (``occ < free_thresh``) or unknown. Details that
matter and that this module copies on purpose:

- In trinary mode an alpha channel is *averaged in* with the colour channels (map_server keeps
  this "to preserve existing behaviour"), so a transparent pixel reads darker.
- In scale mode alpha is left out of the average; a fully transparent pixel (alpha 0) whose
  ``occ`` lies between the thresholds is unknown; other in-between pixels get
  ``int(1 + 98 * (occ - free_thresh) / (occupied_thresh - free_thresh))``, i.e. 1..99.
- In raw mode the (negated) average is the value itself. map_server stores it in an int8
  without a range check; we keep 0..100 and make 101..255 UNKNOWN, as nav2's map_server
  documents, which also reads map_saver's raw "unknown" (255) back as -1.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from factorgraph_nl.errors import MapError

FREE, OCCUPIED, UNKNOWN = 0, 100, -1
MODES = ("trinary", "scale", "raw")

__all__ = ["MODES", "interpret_pixels", "read_image"]


def _tokens_and_offset(data: bytes, count: int) -> tuple[list[bytes], int]:
    """The first ``count`` netpbm header tokens (skipping # comments) and the offset after."""
    tokens: list[bytes] = []
    pos = 0
    while len(tokens) < count:
        while pos < len(data) and data[pos : pos + 1].isspace():
            pos += 1
        if pos < len(data) and data[pos : pos + 1] == b"#":
            end = data.find(b"\n", pos)
            pos = len(data) if end < 0 else end + 1
            continue
        start = pos
        while pos < len(data) and not data[pos : pos + 1].isspace() and data[pos : pos + 1] != b"#":
            pos += 1
        if start == pos:
            raise ValueError("truncated header")
        tokens.append(data[start:pos])
    return tokens, pos + 1  # exactly one whitespace byte separates the header from binary data


def _read_netpbm(path: Path) -> np.ndarray:
    data = path.read_bytes()
    magic = data[:2]
    channels = {b"P2": 1, b"P5": 1, b"P3": 3, b"P6": 3}.get(magic)
    if channels is None:
        raise ValueError(f"not a PGM/PPM file (magic {magic!r}; expected P2, P5, P3 or P6)")
    tokens, offset = _tokens_and_offset(data, 4)
    width, height, maxval = (int(t) for t in tokens[1:4])
    if width <= 0 or height <= 0 or not 0 < maxval < 65536:
        raise ValueError(f"bad size {width}x{height} or maxval {maxval}")
    count = width * height * channels
    if magic in (b"P5", b"P6"):
        dtype = np.dtype(">u2") if maxval > 255 else np.dtype("u1")
        raw = np.frombuffer(data, dtype=dtype, count=count, offset=offset)
    else:
        raw = np.array(data[offset - 1 :].split()[:count], dtype=np.int64)
        if raw.size < count:
            raise ValueError("fewer pixel values than width x height")
    pixels = raw.astype(np.float64).reshape(height, width, channels)
    if maxval != 255:
        pixels = np.round(pixels * (255.0 / maxval))
    return pixels.astype(np.uint8)


def _read_with_pillow(path: Path) -> np.ndarray:
    from PIL import Image  # a matplotlib dependency; imported lazily

    with Image.open(path) as image:
        if image.mode in ("I;16", "I;16B", "I"):
            values = np.asarray(image, dtype=np.float64)
            top = 65535.0 if values.max() > 255 else 255.0
            return np.round(values * (255.0 / top)).astype(np.uint8)[..., None]
        if image.mode == "P":
            image = image.convert("RGBA" if "transparency" in image.info else "RGB")
        elif image.mode in ("LA", "PA"):
            # SDL hands map_server grey+alpha as RGBA, so the grey counts three times.
            image = image.convert("RGBA")
        elif image.mode not in ("L", "RGB", "RGBA"):
            image = image.convert("RGBA" if "A" in image.mode else "RGB")
        pixels = np.asarray(image, dtype=np.uint8)
    return pixels[..., None] if pixels.ndim == 2 else pixels


def read_image(path: Path) -> np.ndarray:
    """Pixels of a map image as uint8 (rows, cols, channels), channels 1 (grey), 3 or 4 (RGBA).

    Row 0 is the TOP image row, as stored in the file.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "tiny.pgm"
    >>> _ = path.write_bytes(b"P5\\n# comment\\n3 2\\n255\\n" + bytes([0, 128, 255, 10, 20, 30]))
    >>> read_image(path)[..., 0].tolist()
    [[0, 128, 255], [10, 20, 30]]
    """
    try:
        if path.suffix.lower() in (".pgm", ".ppm", ".pnm"):
            return _read_netpbm(path)
        return _read_with_pillow(path)
    except FileNotFoundError:
        raise MapError(
            "map image not found",
            value=str(path),
            fix="check the 'image' entry of the map YAML (relative to the YAML's folder)",
        ) from None
    except MapError:
        raise
    except Exception as exc:
        raise MapError(
            "cannot read map image",
            value=str(path),
            fix=f"save it as an 8-bit PGM or PNG ({type(exc).__name__}: {exc})",
        ) from None


def interpret_pixels(
    pixels: np.ndarray,
    *,
    negate: bool,
    occupied_thresh: float,
    free_thresh: float,
    mode: str = "trinary",
) -> np.ndarray:
    """Occupancy values (int8, same rows/cols, image order) of uint8 pixels, per map_server.

    Examples
    --------
    >>> grey = np.array([[[0], [100], [205], [254]]], dtype=np.uint8)
    >>> interpret_pixels(grey, negate=False, occupied_thresh=0.65, free_thresh=0.196).tolist()
    [[100, -1, -1, 0]]
    >>> interpret_pixels(grey, negate=False, occupied_thresh=0.65, free_thresh=0.196,
    ...                  mode="scale").tolist()
    [[100, 89, 1, 0]]
    >>> interpret_pixels(grey, negate=True, occupied_thresh=0.65, free_thresh=0.196,
    ...                  mode="raw").tolist()
    [[-1, -1, 50, 1]]
    """
    channels = pixels.shape[-1]
    has_alpha = channels in (2, 4)
    values = pixels.astype(np.float64)
    if mode == "trinary" or not has_alpha:
        average = values.mean(axis=-1)
    else:
        average = values[..., :-1].mean(axis=-1)
    alpha = values[..., -1] if has_alpha else np.full(average.shape, 255.0)
    if negate:
        average = 255.0 - average
    if mode == "raw":
        raw = np.trunc(average)
        return np.where(raw <= 100, raw, UNKNOWN).astype(np.int8)
    occ = (255.0 - average) / 255.0
    out = np.full(average.shape, UNKNOWN, dtype=np.int8)
    between = (occ <= occupied_thresh) & (occ >= free_thresh)
    if mode == "scale":
        ratio = (occ - free_thresh) / (occupied_thresh - free_thresh)
        scaled = np.trunc(1.0 + 98.0 * ratio).astype(np.int8)
        out = np.where(between & (alpha >= 1.0), scaled, out).astype(np.int8)
    out[occ > occupied_thresh] = OCCUPIED
    out[occ < free_thresh] = FREE
    return out
