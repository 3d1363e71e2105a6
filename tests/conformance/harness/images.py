"""Images of the conformance cases: PAM in, PNG out, per-pixel metrics, diff heat-maps.

Standard library only: an image is (width, height, bytes) with RGBA8 pixels, top row first.
"""
import math
import struct
import zlib


class Image:
    def __init__(self, width, height, data):
        self.width, self.height, self.data = width, height, data


def read_pam(path):
    with open(path, "rb") as f:
        raw = f.read()
    end = raw.index(b"ENDHDR\n") + len(b"ENDHDR\n")
    header = dict(line.split(b" ", 1) for line in raw[:end].split(b"\n")[1:-2])
    w, h = int(header[b"WIDTH"]), int(header[b"HEIGHT"])
    if int(header[b"DEPTH"]) != 4 or int(header[b"MAXVAL"]) != 255:
        raise ValueError(f"{path}: expected RGBA8 PAM")
    data = raw[end:end + w * h * 4]
    if len(data) != w * h * 4:
        raise ValueError(f"{path}: truncated")
    return Image(w, h, data)


def write_png(path, img, opaque=False):
    """Writes an RGBA8 PNG (filter type 0 on every row); `opaque` drops alpha so that a
    viewer shows the colour channels of pixels whose alpha is 0."""
    if opaque:
        data = bytearray(img.data)
        data[3::4] = b"\xff" * (len(data) // 4)
        img = Image(img.width, img.height, bytes(data))
    stride = img.width * 4
    rows = b"".join(b"\0" + img.data[y * stride:(y + 1) * stride] for y in range(img.height))

    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body
                + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))

    ihdr = struct.pack(">IIBBBBB", img.width, img.height, 8, 6, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr)
                + chunk(b"IDAT", zlib.compress(rows, 6)) + chunk(b"IEND", b""))


def pixel_diffs(a, b):
    """Max channel difference of each pixel (a list of ints), or None when sizes differ."""
    if (a.width, a.height) != (b.width, b.height):
        return None
    if a.data == b.data:
        return [0] * (a.width * a.height)
    da, db = a.data, b.data
    out = []
    for i in range(0, len(da), 4):
        out.append(max(abs(da[i] - db[i]), abs(da[i + 1] - db[i + 1]),
                       abs(da[i + 2] - db[i + 2]), abs(da[i + 3] - db[i + 3])))
    return out


def metrics(a, b):
    """Max channel difference, shares of pixels over 1, 8 and 32 levels, PSNR in dB."""
    diffs = pixel_diffs(a, b)
    if diffs is None:
        return {"size_mismatch": f"{a.width}x{a.height} vs {b.width}x{b.height}",
                "max": 255, "over1": 1.0, "over8": 1.0, "over32": 1.0, "psnr": 0.0}
    n = len(diffs) or 1
    if a.data == b.data:
        sq = 0
    else:
        sq = sum((x - y) * (x - y) for x, y in zip(a.data, b.data))
    mse = sq / (n * 4)
    return {
        "max": max(diffs, default=0),
        "over1": sum(1 for d in diffs if d > 1) / n,
        "over8": sum(1 for d in diffs if d > 8) / n,
        "over32": sum(1 for d in diffs if d > 32) / n,
        "psnr": math.inf if mse == 0 else 10.0 * math.log10(255.0 * 255.0 / mse),
    }


def heat_map(ours, ref):
    """Where and how much the images differ: equal pixels show ours dimmed to a quarter,
    differences of 1 level blue, up to 8 green, up to 32 yellow, more red."""
    diffs = pixel_diffs(ours, ref)
    if diffs is None:
        return Image(1, 1, b"\xff\0\0\xff")
    out = bytearray(len(diffs) * 4)
    d = ours.data
    for i, v in enumerate(diffs):
        j = i * 4
        if v == 0:
            lum = (d[j] * 3 + d[j + 1] * 6 + d[j + 2]) // 40
            out[j:j + 4] = bytes((lum, lum, lum, 255))
        elif v <= 1:
            out[j:j + 4] = b"\x30\x60\xff\xff"
        elif v <= 8:
            out[j:j + 4] = b"\x20\xd0\x40\xff"
        elif v <= 32:
            out[j:j + 4] = b"\xff\xe0\x20\xff"
        else:
            out[j:j + 4] = b"\xff\x20\x20\xff"
    return Image(ours.width, ours.height, bytes(out))
