"""A small PNG reader and writer (zlib + struct, no third-party package) and the image checks of
the browser tests.

read_png decodes what Chromium's Page.captureScreenshot writes: 8-bit greyscale, RGB, RGBA (and
greyscale + alpha), non-interlaced, with any of the five scanline filters. Images are kept as
(width, height, rgb) where rgb is a bytes object of width * height * 3 bytes, rows top to bottom;
alpha is dropped (a page screenshot is opaque)."""
import struct
import zlib

_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_CHANNELS = {0: 1, 2: 3, 4: 2, 6: 4}  # colour type -> samples per pixel


class PngError(ValueError):
    pass


def _unfilter(raw, width, height, bpp):
    """Undoes the per-scanline filters; returns the pixel bytes, rows concatenated."""
    stride = width * bpp
    out = bytearray(stride * height)
    prev = bytearray(stride)
    pos = 0
    for y in range(height):
        if pos >= len(raw):
            raise PngError("truncated image data")
        ftype = raw[pos]
        line = bytearray(raw[pos + 1:pos + 1 + stride])
        pos += 1 + stride
        if len(line) != stride:
            raise PngError("truncated scanline")
        if ftype == 0:
            pass
        elif ftype == 1:  # Sub
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 0xFF
        elif ftype == 2:  # Up
            line = bytearray((a + b) & 0xFF for a, b in zip(line, prev))
        elif ftype == 3:  # Average
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 0xFF
        elif ftype == 4:  # Paeth
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                if pa <= pb and pa <= pc:
                    pred = a
                elif pb <= pc:
                    pred = b
                else:
                    pred = c
                line[i] = (line[i] + pred) & 0xFF
        else:
            raise PngError(f"bad filter type {ftype} on row {y}")
        out[y * stride:(y + 1) * stride] = line
        prev = line
    return bytes(out)


def read_png(data):
    """Decodes PNG bytes; returns (width, height, rgb bytes)."""
    if not data.startswith(_SIGNATURE):
        raise PngError("not a PNG file")
    pos = len(_SIGNATURE)
    width = height = None
    depth = ctype = interlace = None
    idat = []
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, ctype, _comp, _filt, interlace = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    if width is None:
        raise PngError("no IHDR chunk")
    if depth != 8 or ctype not in _CHANNELS or interlace != 0:
        raise PngError(f"unsupported PNG: bit depth {depth}, colour type {ctype}, interlace {interlace}"
                       " (only 8-bit grey/RGB/RGBA, non-interlaced)")
    channels = _CHANNELS[ctype]
    pixels = _unfilter(zlib.decompress(b"".join(idat)), width, height, channels)
    if channels == 3:
        rgb = pixels
    elif channels == 4:
        rgba = memoryview(pixels)
        out = bytearray(width * height * 3)
        out[0::3] = rgba[0::4]
        out[1::3] = rgba[1::4]
        out[2::3] = rgba[2::4]
        rgb = bytes(out)
    else:  # grey, grey + alpha
        grey = pixels[::channels]
        out = bytearray(width * height * 3)
        out[0::3] = grey
        out[1::3] = grey
        out[2::3] = grey
        rgb = bytes(out)
    return width, height, rgb


def read_png_file(path):
    with open(path, "rb") as f:
        return read_png(f.read())


def _chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)


def write_png(path, width, height, rgb):
    """Writes an 8-bit RGB PNG (filter 0 on every row)."""
    stride = width * 3
    if len(rgb) != stride * height:
        raise ValueError("rgb size does not match width x height x 3")
    raw = bytearray()
    for y in range(height):
        raw.append(0)
        raw += rgb[y * stride:(y + 1) * stride]
    data = (_SIGNATURE + _chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + _chunk(b"IDAT", zlib.compress(bytes(raw), 6)) + _chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(data)


def crop(img, x0, y0, x1, y1):
    """The sub-image [x0, x1) x [y0, y1)."""
    width, _height, rgb = img
    rows = [rgb[(y * width + x0) * 3:(y * width + x1) * 3] for y in range(y0, y1)]
    return x1 - x0, y1 - y0, b"".join(rows)


def colour_count(img):
    """The number of distinct colours."""
    _w, _h, rgb = img
    return len({rgb[i:i + 3] for i in range(0, len(rgb), 3)})


def dominant_colour(img):
    """(colour bytes, fraction of pixels) of the most frequent colour."""
    w, h, rgb = img
    counts = {}
    for i in range(0, len(rgb), 3):
        c = rgb[i:i + 3]
        counts[c] = counts.get(c, 0) + 1
    colour = max(counts, key=counts.get)
    return colour, counts[colour] / float(w * h)


def compare(actual, expected, threshold):
    """Compares two images of the same size pixel by pixel: a pixel differs when any channel
    differs by more than `threshold`. Returns (fraction of pixels that differ, diff image): the
    diff image is the expected image dimmed to a quarter, with differing pixels in red."""
    aw, ah, a = actual
    ew, eh, e = expected
    if (aw, ah) != (ew, eh):
        raise ValueError(f"sizes differ: {aw}x{ah} vs {ew}x{eh}")
    n = aw * ah
    # Per-channel absolute difference without a Python loop per byte: bytes.translate cannot do
    # two-operand arithmetic, so go through ints in chunks of rows (fast enough at 1280x800).
    diff = bytearray(e[i] >> 2 for i in range(len(e)))
    differing = 0
    for p in range(n):
        i = p * 3
        if (abs(a[i] - e[i]) > threshold or abs(a[i + 1] - e[i + 1]) > threshold
                or abs(a[i + 2] - e[i + 2]) > threshold):
            differing += 1
            diff[i] = 255
            diff[i + 1] = 0
            diff[i + 2] = 0
    return differing / float(n), (aw, ah, bytes(diff))


# --- the lab's screenshot checks -----------------------------------------------------------------

WIDTH, HEIGHT = 1280, 800
# The control panel's region in the lab's layout at 1280x800 (it is still while the crawler plays).
PANEL_WIDTH = 380
# A pixel differs when a channel differs by more than PIXEL_THRESHOLD; at most MAX_DIFFERING of the
# whole picture may differ (the crawler, its ruler and the kymograph move between two screenshots
# a few frames apart: about 1-2% of the pixels in the native lab at 60 vs 75 frames) and at most
# MAX_PANEL_DIFFERING of the panel. A missing panel, a wrong scale or font, a shifted layout or a
# blank view differ far more.
PIXEL_THRESHOLD = 48
MAX_DIFFERING = 0.03
MAX_PANEL_DIFFERING = 0.01


def screenshot_problems(img):
    """What is wrong with a screenshot of the lab whatever the golden says: its size, a blank
    page, no panel. Returns a list of sentences (empty: nothing)."""
    w, h, _rgb = img
    if (w, h) != (WIDTH, HEIGHT):
        return [f"the screenshot is {w}x{h}, not {WIDTH}x{HEIGHT}"]
    problems = []
    colour, share = dominant_colour(img)
    if colour_count(img) < 32 or share > 0.95:
        problems.append(f"the page looks blank: {share:.1%} of it is #{colour.hex()}")
    panel = crop(img, 0, 0, PANEL_WIDTH, HEIGHT)
    colour, share = dominant_colour(panel)
    if colour_count(panel) < 16 or share > 0.95:
        problems.append(f"no control panel at x < {PANEL_WIDTH}: {share:.1%} of it is #{colour.hex()}")
    return problems


def compare_with_golden(img, golden):
    """Returns (fraction of the picture that differs, fraction of the panel, diff image, ok)."""
    fraction, diff = compare(img, golden, PIXEL_THRESHOLD)
    panel_fraction, _ = compare(crop(img, 0, 0, PANEL_WIDTH, HEIGHT),
                                crop(golden, 0, 0, PANEL_WIDTH, HEIGHT), PIXEL_THRESHOLD)
    ok = fraction <= MAX_DIFFERING and panel_fraction <= MAX_PANEL_DIFFERING
    return fraction, panel_fraction, diff, ok
