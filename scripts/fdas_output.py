"""Reading an fdas output directory: ParaView series (.pvd) and their files.

Shared by the rendering scripts (render_final_shape.py, render_vorticity.py).
"""
import os
import sys
import xml.etree.ElementTree as ET


def read_pvd(directory, name="solid.pvd"):
    """[(time, absolute path)] of the data sets listed in DIRECTORY/NAME."""
    pvd = os.path.join(directory, name)
    if not os.path.exists(pvd):
        raise SystemExit("%s: no %s (is '%s' an fdas output directory, and was "
                         "its postprocessor listed?)"
                         % (os.path.basename(sys.argv[0]), pvd,
                            directory))
    root = ET.parse(pvd).getroot()
    records = [(float(ds.get("timestep")), os.path.join(directory,
                                                        ds.get("file")))
               for ds in root.iter("DataSet")]
    if not records:
        raise SystemExit("%s lists no data sets" % pvd)
    return records


def pick(records, spec):
    """The record at time SPEC (nearest), or the last one for 'last'."""
    if spec == "last":
        return records[-1]
    t = float(spec)
    return min(records, key=lambda r: abs(r[0] - t))


# ---- VTK XML files without VTK: fdas's grids and markers (ascii, or binary
# zlib-compressed: 'Output format' of `fluid visualization`) and deal.II's .vtu

_DTYPES = {"Float32": "<f4", "Float64": "<f8", "Int32": "<i4", "Int64": "<i8",
           "UInt8": "u1", "UInt32": "<u4", "UInt64": "<u8"}


def _array(element, header_type, byte_order="LittleEndian"):
    """The values of one <DataArray> (ascii, or base64 of a header of
    HEADER_TYPE numbers followed by zlib blocks, vtkZLibDataCompressor)."""
    import base64
    import zlib

    import numpy as np
    order = ">" if byte_order == "BigEndian" else "<"
    dtype = np.dtype(_DTYPES[element.get("type")]).newbyteorder(order)
    text = (element.text or "").strip()
    if element.get("format", "ascii") == "ascii":
        return np.array(text.split(), dtype=dtype)
    raw = text.encode()
    htype = np.dtype(_DTYPES[header_type]).newbyteorder(order)
    first = base64.b64decode(raw[:4 * ((3 * htype.itemsize + 2) // 3)])
    nblocks = int(np.frombuffer(first[:htype.itemsize], htype)[0])
    hlen = 4 * (((3 + nblocks) * htype.itemsize + 2) // 3)
    header = np.frombuffer(base64.b64decode(raw[:hlen])[
        :(3 + nblocks) * htype.itemsize], htype)
    data = base64.b64decode(raw[hlen:])
    out, pos = [], 0
    for size in header[3:]:
        out.append(zlib.decompress(data[pos:pos + int(size)]))
        pos += int(size)
    return np.frombuffer(b"".join(out), dtype)


def _pieces(path):
    """The piece files of a parallel file (.pvtr, .pvtu), or [path]."""
    root = ET.parse(path).getroot()
    if root.get("type", "").startswith("P"):
        return [os.path.join(os.path.dirname(path), p.get("Source"))
                for p in root.iter("Piece")]
    return [path]


def read_rectilinear(path, field):
    """(x, y, z point coordinates, {extent: cell values}) of FIELD in a .vtr
    or all pieces of a .pvtr; values of a piece shaped (nz, ny, nx[, ncomp])."""
    import numpy as np
    pieces = []
    for piece in _pieces(path):
        root = ET.parse(piece).getroot()
        htype = root.get("header_type", "UInt32")
        order = root.get("byte_order", "LittleEndian")
        p = root.find("RectilinearGrid/Piece")
        ext = [int(v) for v in p.get("Extent").split()]
        coords = [_array(a, htype, order) for a in p.find("Coordinates")]
        arr = [a for a in p.find("CellData") if a.get("Name") == field]
        if not arr:
            raise SystemExit("%s has no cell field '%s'" % (piece, field))
        n = [max(ext[2 * d + 1] - ext[2 * d], 1) for d in range(3)]
        nc = int(arr[0].get("NumberOfComponents", "1"))
        v = _array(arr[0], htype, order).reshape(n[2], n[1], n[0], nc)
        pieces.append((ext, coords, v if nc > 1 else v[..., 0]))
    lo = [min(e[2 * d] for e, _, _ in pieces) for d in range(3)]
    hi = [max(e[2 * d + 1] for e, _, _ in pieces) for d in range(3)]
    xyz = [np.zeros(hi[d] - lo[d] + 1) for d in range(3)]
    shape = [max(hi[d] - lo[d], 1) for d in (2, 1, 0)]
    values = None
    for ext, coords, v in pieces:
        for d in range(3):
            xyz[d][ext[2 * d] - lo[d]:ext[2 * d + 1] - lo[d] + 1] = coords[d]
        if values is None:
            values = np.zeros(shape + list(v.shape[3:]))
        sl = tuple(slice(ext[2 * d] - lo[d], ext[2 * d] - lo[d] + v.shape[i])
                   for i, d in enumerate((2, 1, 0)))
        values[sl] = v
    return xyz[0], xyz[1], xyz[2], values


def read_unstructured(path):
    """(points [n, 3], list of cells as point-index arrays) of a .vtu or all
    pieces of a .pvtu (points of later pieces offset)."""
    import numpy as np
    points, cells = [], []
    offset = 0
    for piece in _pieces(path):
        root = ET.parse(piece).getroot()
        htype = root.get("header_type", "UInt32")
        order = root.get("byte_order", "LittleEndian")
        p = root.find("UnstructuredGrid/Piece")
        pts = _array(p.find("Points/DataArray"), htype, order).reshape(-1, 3)
        arrays = {a.get("Name"): a for a in p.find("Cells")}
        conn = _array(arrays["connectivity"], htype, order)
        ends = _array(arrays["offsets"], htype, order)
        start = 0
        for end in ends:
            cells.append(conn[start:end] + offset)
            start = end
        points.append(pts)
        offset += len(pts)
    return np.concatenate(points), cells
