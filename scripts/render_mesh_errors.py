#!/usr/bin/python3
"""A rendered view of a mesh with the ground-truth points farther than 3 cm from it
highlighted (PUMA's Fig. 3), as a PNG.

The mesh (PLY, e.g. a run's mesh.ply) is rasterised with a depth buffer and Lambert shading
in an orthographic top or oblique view; ground-truth points (PLY or KITTI .bin, e.g. the
simulator's ground_truth.ply) farther than --threshold from the mesh are drawn over it in
colour by distance, where no surface hides them. The title gives their share of the
ground-truth points in view.

    scripts/render_mesh_errors.py --mesh results/puma/mesh.ply --gt data/city/ground_truth.ply \
        --out puma_errors.png [--view top] [--crop XMIN XMAX YMIN YMAX]

Distance of a point to the mesh: the exact point-triangle distance to the nearest of the
--candidates triangles whose centroids are closest (scipy kd-tree). It can only overestimate,
where a triangle is much larger than the spacing of its neighbours' centroids. `lidarmesh
evaluate map` reports the same figure (far_percent) against 10^7 samples of the mesh, which
overestimates by up to the sample spacing, so its figure is the higher one. By default the
view, and the ground truth counted, is the mesh's bounding box (x-y) plus --margin.
"""
import argparse
import os
import sys

import numpy as np

from plot_common import fail, pyplot


PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2",
             "int16": "i2", "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4",
             "uint": "u4", "uint32": "u4", "float": "f4", "float32": "f4", "double": "f8",
             "float64": "f8"}


# --- reading -------------------------------------------------------------------------------

def parse_header(path, data):
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        fail(f"{path}: not a PLY file (no 'ply' ... 'end_header' header)")
    body = data.index(b"\n", end) + 1
    fmt, elements = None, []
    for number, line in enumerate(data[:end].decode("ascii", "replace").splitlines(), 1):
        words = line.split()
        if not words or words[0] in ("ply", "comment", "obj_info"):
            continue
        if words[0] == "format":
            fmt = words[1]
        elif words[0] == "element":
            elements.append({"name": words[1], "count": int(words[2]), "props": []})
        elif words[0] == "property" and elements:
            types = words[1:-1]
            if any(t not in PLY_TYPES for t in types if t != "list"):
                fail(f"{path}: header line {number}: unknown property type in '{line}'")
            elements[-1]["props"].append((words[-1], types))
    if fmt not in ("binary_little_endian", "binary_big_endian", "ascii"):
        fail(f"{path}: unknown PLY format '{fmt}'")
    return fmt, elements, body


def read_element_binary(path, data, offset, element, endian):
    """(structured array of the scalar properties, list property as N x 3 or None, offset)."""
    props, count = element["props"], element["count"]
    lists = [(name, types) for name, types in props if types[0] == "list"]
    fields = []
    for name, types in props:
        if types[0] == "list":  # fast path: every list has 3 entries (a triangle)
            fields += [("__n_" + name, endian + PLY_TYPES[types[1]]),
                       (name, endian + PLY_TYPES[types[2]], (3,))]
        else:
            fields.append((name, endian + PLY_TYPES[types[0]]))
    dtype = np.dtype(fields)
    if offset + dtype.itemsize * count <= len(data):
        array = np.frombuffer(data, dtype=dtype, count=count, offset=offset)
        if all((array["__n_" + n] == 3).all() for n, _ in lists):
            triangles = array[lists[0][0]].astype(np.int64) if lists else None
            return array, triangles, offset + dtype.itemsize * count
    if not lists:
        fail(f"{path}: element '{element['name']}' is truncated")
    if len(lists) > 1 or len(props) > 1:
        fail(f"{path}: element '{element['name']}' mixes a list with other properties and "
             "has faces that are not triangles; not supported here")
    # Polygons: read one by one and split into fans (v0, vi, vi+1), as lidarmesh reads them.
    count_type = np.dtype(endian + PLY_TYPES[lists[0][1][1]])
    index_type = np.dtype(endian + PLY_TYPES[lists[0][1][2]])
    triangles = []
    for _ in range(count):
        if offset + count_type.itemsize > len(data):
            fail(f"{path}: element '{element['name']}' is truncated")
        n = int(np.frombuffer(data, count_type, 1, offset)[0])
        offset += count_type.itemsize
        if offset + n * index_type.itemsize > len(data):
            fail(f"{path}: element '{element['name']}' is truncated")
        v = np.frombuffer(data, index_type, n, offset)
        offset += n * index_type.itemsize
        triangles += [(v[0], v[k], v[k + 1]) for k in range(1, n - 1)]
    return None, np.array(triangles, dtype=np.int64).reshape(-1, 3), offset


def read_element_ascii(path, tokens, offset, element):
    props, count = element["props"], element["count"]
    if any(types[0] == "list" for _, types in props):
        triangles = []
        for _ in range(count):
            n = int(float(tokens[offset]))
            v = [int(float(t)) for t in tokens[offset + 1:offset + 1 + n]]
            offset += 1 + n
            triangles += [(v[0], v[k], v[k + 1]) for k in range(1, n - 1)]
        return None, np.array(triangles, dtype=np.int64).reshape(-1, 3), offset
    width = len(props)
    values = np.array(tokens[offset:offset + width * count], dtype=np.float64)
    if len(values) != width * count:
        fail(f"{path}: element '{element['name']}' is truncated")
    array = np.zeros(count, dtype=[(name, "f8") for name, _ in props])
    for i, (name, _) in enumerate(props):
        array[name] = values[i::width]
    return array, None, offset + width * count


def read_ply(path, need_faces):
    """(vertices N x 3, triangles M x 3 or None) of a PLY file."""
    if not os.path.isfile(path):
        fail(f"{path}: no such PLY file")
    with open(path, "rb") as f:
        data = f.read()
    fmt, elements, offset = parse_header(path, data)
    tokens = data[offset:].split() if fmt == "ascii" else None
    offset = 0 if fmt == "ascii" else offset
    endian = "<" if fmt == "binary_little_endian" else ">"
    vertices = triangles = None
    for element in elements:
        if fmt == "ascii":
            array, lists, offset = read_element_ascii(path, tokens, offset, element)
        else:
            array, lists, offset = read_element_binary(path, data, offset, element, endian)
        if element["name"] == "vertex":
            names = array.dtype.names or ()
            if not all(c in names for c in "xyz"):
                fail(f"{path}: the vertex element has no x, y, z properties")
            vertices = np.stack([array[c].astype(np.float64) for c in "xyz"], axis=1)
        elif element["name"] == "face":
            triangles = lists
    if vertices is None or len(vertices) == 0:
        fail(f"{path}: no vertices")
    if need_faces:
        if triangles is None or len(triangles) == 0:
            fail(f"{path}: no faces; --mesh needs a triangle mesh")
        if triangles.min() < 0 or triangles.max() >= len(vertices):
            fail(f"{path}: a face references a vertex outside 0..{len(vertices) - 1}")
    return vertices, triangles


def read_cloud(path):
    if path.endswith(".bin"):
        if not os.path.isfile(path):
            fail(f"{path}: no such point cloud")
        raw = np.fromfile(path, dtype=np.float32)
        if raw.size == 0 or raw.size % 4:
            fail(f"{path}: not a KITTI .bin cloud (x y z intensity float32)")
        return raw.reshape(-1, 4)[:, :3].astype(np.float64)
    if not path.endswith(".ply"):
        fail(f"{path}: unknown point cloud type; give a .ply or a KITTI .bin")
    return read_ply(path, need_faces=False)[0]


# --- distances -----------------------------------------------------------------------------

def segment_distance(p, a, b):
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab),
                                                              1e-300), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[:, None] * ab), axis=1)


def point_triangle_distance(p, a, b, c):
    """Exact distance of each p to the triangle (a, b, c): the plane distance when p projects
    inside, else the nearest edge."""
    v0, v1, v2 = b - a, c - a, p - a
    d00, d01, d11 = (np.einsum("ij,ij->i", x, y) for x, y in ((v0, v0), (v0, v1), (v1, v1)))
    d20, d21 = np.einsum("ij,ij->i", v2, v0), np.einsum("ij,ij->i", v2, v1)
    denom = d00 * d11 - d01 * d01
    ok = denom > 1e-18 * np.maximum(d00 * d11, 1e-300)
    denom = np.where(ok, denom, 1.0)
    v = (d11 * d20 - d01 * d21) / denom
    w = (d00 * d21 - d01 * d20) / denom
    inside = ok & (v >= 0) & (w >= 0) & (v + w <= 1)
    normal = np.cross(v0, v1)
    plane = np.abs(np.einsum("ij,ij->i", v2, normal)) / np.maximum(
        np.linalg.norm(normal, axis=1), 1e-300)
    edges = np.minimum(np.minimum(segment_distance(p, a, b), segment_distance(p, b, c)),
                       segment_distance(p, c, a))
    return np.where(inside, plane, edges)


def mesh_distances(points, vertices, triangles, candidates):
    try:
        from scipy.spatial import cKDTree
    except ImportError:
        fail("scipy is missing: install Debian's python3-scipy (scripts/install_deps.sh)")
    tri = vertices[triangles]  # M x 3 x 3
    tree = cKDTree(tri.mean(axis=1))
    k = min(candidates, len(triangles))
    out = np.empty(len(points))
    for start in range(0, len(points), 100000):
        p = points[start:start + 100000]
        _, nearest = tree.query(p, k=k, workers=-1)
        nearest = nearest.reshape(len(p), k)
        pp = np.repeat(p, k, axis=0)
        t = tri[nearest.ravel()]
        d = point_triangle_distance(pp, t[:, 0], t[:, 1], t[:, 2])
        out[start:start + len(p)] = d.reshape(len(p), k).min(axis=1)
    return out


# --- rendering -----------------------------------------------------------------------------

def view_rotation(azimuth, elevation):
    """World -> camera: rows are the image right, image up and towards-the-viewer axes. The
    camera looks along the heading `azimuth` (from +x, counter-clockwise), down by
    `elevation`."""
    az, el = np.radians(azimuth), np.radians(elevation)
    ahead = np.array([np.cos(az), np.sin(az), 0.0])  # the view direction, on the ground
    right = np.array([np.sin(az), -np.cos(az), 0.0])
    toward = np.cos(el) * -ahead + np.sin(el) * np.array([0.0, 0.0, 1.0])
    up = np.cross(toward, right)
    return np.stack([right, up, toward])


def lattice(n):
    """Barycentric points (i/n, j/n) of a triangle, i + j <= n; the centroid for n = 0."""
    if n == 0:
        return np.array([[1 / 3, 1 / 3]])
    i, j = np.meshgrid(np.arange(n + 1), np.arange(n + 1), indexing="ij")
    keep = i + j <= n
    return np.stack([i[keep], j[keep]], axis=1) / n


class Raster:
    """An orthographic camera over the given camera-space x-y box, fitted into size x size
    pixels (square pixels)."""

    def __init__(self, lo, hi, size):
        self.lo = lo
        self.pixel = max((hi[0] - lo[0]) / size, (hi[1] - lo[1]) / size)
        self.width = max(1, int(np.ceil((hi[0] - lo[0]) / self.pixel)))
        self.height = max(1, int(np.ceil((hi[1] - lo[1]) / self.pixel)))

    def pixels(self, xy):
        col = np.floor((xy[:, 0] - self.lo[0]) / self.pixel).astype(np.int64)
        row = self.height - 1 - np.floor((xy[:, 1] - self.lo[1]) / self.pixel).astype(np.int64)
        ok = (col >= 0) & (col < self.width) & (row >= 0) & (row < self.height)
        return row * self.width + col, ok


def rasterise(cam_vertices, triangles, raster, light):
    """Depth (towards the viewer, -inf = empty) and Lambert shade of each pixel: each triangle
    is sampled on a barycentric lattice of at most half a pixel, nearest sample wins."""
    a, b, c = (cam_vertices[triangles[:, k]] for k in range(3))
    normal = np.cross(b - a, c - a)
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-300)
    shade = 0.25 + 0.75 * np.abs(normal @ light)  # two-sided
    edge = np.max([np.linalg.norm((x - y)[:, :2], axis=1) for x, y in ((a, b), (b, c), (c, a))],
                  axis=0) / raster.pixel
    steps = np.minimum(np.ceil(edge / 0.5), 2000).astype(np.int64)
    steps[edge < 0.5] = 0  # smaller than a pixel: its centroid
    depth = np.full(raster.width * raster.height, -np.inf)
    image = np.zeros(raster.width * raster.height)
    for n in np.unique(steps):
        group = np.nonzero(steps == n)[0]
        uv = lattice(int(n))
        for chunk in np.array_split(group, max(1, len(group) * len(uv) // 4000000)):
            ta, tb, tc = a[chunk, None], b[chunk, None], c[chunk, None]
            pts = (ta + uv[None, :, 0, None] * (tb - ta) + uv[None, :, 1, None] * (tc - ta))
            pts = pts.reshape(-1, 3)
            s = np.repeat(shade[chunk], len(uv))
            pix, ok = raster.pixels(pts)
            pix, z, s = pix[ok], pts[ok, 2], s[ok]
            order = np.lexsort((z, pix))
            pix, z, s = pix[order], z[order], s[order]
            last = np.r_[pix[1:] != pix[:-1], True]  # the nearest sample of each pixel
            pix, z, s = pix[last], z[last], s[last]
            nearer = z > depth[pix]
            depth[pix[nearer]], image[pix[nearer]] = z[nearer], s[nearer]
    return depth, image


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("--mesh", required=True, metavar="PLY", help="the mesh (PLY)")
    parser.add_argument("--gt", required=True, metavar="CLOUD",
                        help="ground-truth points (.ply or KITTI .bin)")
    parser.add_argument("--out", required=True, metavar="PNG", help="output image")
    parser.add_argument("--threshold", type=float, default=0.03,
                        help="highlight points farther than this from the mesh [m] (default 0.03)")
    parser.add_argument("--max-distance", type=float, default=0.5,
                        help="top of the colour scale [m] (default 0.5)")
    parser.add_argument("--view", choices=["oblique", "top"], default="oblique",
                        help="oblique (default) or top-down (x right, y up)")
    parser.add_argument("--azimuth", type=float, default=60.0,
                        help="oblique view: heading the camera looks along, from +x "
                             "counter-clockwise [deg] (default 60)")
    parser.add_argument("--elevation", type=float, default=45.0,
                        help="oblique view: angle the camera looks down [deg] (default 45; "
                             "0 with --azimuth 0 is a front view along +x, e.g. the wall)")
    parser.add_argument("--crop", type=float, nargs=4, metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                        help="world x-y box to show and count [m] (default: the mesh's box)")
    parser.add_argument("--margin", type=float, default=1.0,
                        help="added to the mesh's box on every side [m] (default 1)")
    parser.add_argument("--size", type=int, default=1600,
                        help="the rendered view fits in SIZE x SIZE pixels (default 1600)")
    parser.add_argument("--candidates", type=int, default=8,
                        help="triangles tried for each point's distance (default 8)")
    parser.add_argument("--max-points", type=int, default=2000000,
                        help="use a random subset of this many ground-truth points in view "
                             "(default 2,000,000; 0 = all)")
    parser.add_argument("--title", help="figure title")
    args = parser.parse_args()
    if args.threshold <= 0 or args.max_distance <= args.threshold:
        fail("need 0 < --threshold < --max-distance")
    if not 64 <= args.size <= 8000:
        fail("--size must be 64..8000 pixels")
    if args.crop and not (args.crop[0] < args.crop[1] and args.crop[2] < args.crop[3]):
        fail(f"--crop {args.crop}: need XMIN < XMAX and YMIN < YMAX")
    return args


def in_box(args, vertices, triangles, gt):
    """The triangles and ground-truth points within the x-y box, and the box."""
    if args.crop:
        box = args.crop
    else:
        lo, hi = vertices[:, :2].min(0) - args.margin, vertices[:, :2].max(0) + args.margin
        box = [lo[0], hi[0], lo[1], hi[1]]
    x0, x1, y0, y1 = box

    def inside(p):
        return (p[:, 0] >= x0) & (p[:, 0] <= x1) & (p[:, 1] >= y0) & (p[:, 1] <= y1)

    shown = triangles[inside(vertices)[triangles].all(axis=1)]
    gt = gt[inside(gt)]
    where = f"in the box x {x0:.1f}..{x1:.1f}, y {y0:.1f}..{y1:.1f}"
    if len(shown) == 0:
        fail(f"{args.mesh}: no triangle {where}")
    if len(gt) == 0:
        fail(f"{args.gt}: no point {where}")
    return shown, gt, box


def render(args, vertices, triangles, gt, distance, cmap, norm):
    """The shaded mesh with the far ground-truth points (3 x 3 pixels, nearest on top) where
    no surface hides them: (H x W x 3 image, raster, camera-space box lo, hi)."""
    # The top view looks along +y, straight down: x to the right, y up.
    rotation = view_rotation(90.0, 90.0) if args.view == "top" else \
        view_rotation(args.azimuth, args.elevation)
    used = np.unique(triangles)
    cam = np.zeros_like(vertices)
    cam[used] = vertices[used] @ rotation.T
    cam_gt = gt @ rotation.T
    lo = np.minimum(cam[used, :2].min(0), cam_gt[:, :2].min(0))
    hi = np.maximum(cam[used, :2].max(0), cam_gt[:, :2].max(0))
    pad = 0.02 * (hi - lo).max()
    lo, hi = lo - pad, hi + pad
    raster = Raster(lo, hi, args.size)
    light = np.array([-0.3, 0.0, 1.0])  # from near the viewer, a little from the left
    depth, shade = rasterise(cam, triangles, raster, light / np.linalg.norm(light))

    rgb = np.ones((raster.height * raster.width, 3))
    filled = np.isfinite(depth)
    rgb[filled] = shade[filled, None] * np.array([0.78, 0.80, 0.84])
    pix, ok = raster.pixels(cam_gt[:, :2])
    show = (distance > args.threshold) & ok
    show[show] = cam_gt[show, 2] >= depth[pix[show]] - (0.05 + 2 * raster.pixel)
    order = np.nonzero(show)[0][np.argsort(cam_gt[show, 2])]
    row, col = np.divmod(pix[order], raster.width)
    point_rgb = cmap(norm(np.minimum(distance[order], args.max_distance)))[:, :3]
    image = rgb.reshape(raster.height, raster.width, 3)
    for dr in (-1, 0, 1):
        for dc in (-1, 0, 1):
            r, c = np.clip(row + dr, 0, raster.height - 1), np.clip(col + dc, 0, raster.width - 1)
            image[r, c] = point_rgb
    return image, raster, lo, hi


def save_figure(args, plt, image, raster, lo, hi, cmap, norm, title):
    from matplotlib import cm
    # Inches: the image (about one figure pixel a raster pixel), labels, title, colour bar.
    image_w = 8.6 * min(1.0, raster.width / raster.height)
    image_h = image_w * raster.height / raster.width
    left, bottom = (0.9, 0.6) if args.view == "top" else (0.15, 0.15)
    fig_w, fig_h = max(8.0, left + image_w + 1.5), bottom + max(image_h, 3.5) + 0.8
    fig = plt.figure(figsize=(fig_w, fig_h), dpi=max(80, raster.width / image_w))
    ax = fig.add_axes([left / fig_w, (bottom + (max(image_h, 3.5) - image_h) / 2) / fig_h,
                       image_w / fig_w, image_h / fig_h])
    if args.view == "top":
        ax.imshow(image, extent=(lo[0], hi[0], lo[1], hi[1]), interpolation="nearest")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
    else:
        ax.imshow(image, interpolation="nearest")
        ax.set_axis_off()
        span = hi[0] - lo[0]
        bar = 10 ** np.floor(np.log10(0.25 * span))  # a scale bar of 1, 2 or 5 x 10^k m
        bar *= 5 if 5 * bar < 0.3 * span else 2 if 2 * bar < 0.3 * span else 1
        px = bar / raster.pixel
        ax.plot([20, 20 + px], [raster.height - 20] * 2, color="black", lw=3)
        ax.text(20 + px / 2, raster.height - 30, f"{bar:g} m", ha="center", va="bottom")
    bar_ax = fig.add_axes([(left + image_w + 0.3) / fig_w,
                           (bottom + 0.15 * max(image_h, 3.5)) / fig_h, 0.2 / fig_w,
                           0.7 * max(image_h, 3.5) / fig_h])
    fig.colorbar(cm.ScalarMappable(norm=norm, cmap=cmap), cax=bar_ax,
                 label="ground-truth point to mesh [m]")
    fig.suptitle(title, fontsize=10, y=1 - 0.1 / fig_h, va="top")
    fig.savefig(args.out)
    plt.close(fig)


def main():
    args = parse_args()
    vertices, triangles = read_ply(args.mesh, need_faces=True)
    shown, gt, (x0, x1, y0, y1) = in_box(args, vertices, triangles, read_cloud(args.gt))
    total = len(gt)
    if 0 < args.max_points < len(gt):  # a uniform subset: the share stays unbiased
        gt = gt[np.random.default_rng(0).choice(len(gt), args.max_points, replace=False)]
    # Against the whole mesh: a point near the box's edge may be nearest to a triangle beyond.
    distance = mesh_distances(gt, vertices, triangles, args.candidates)
    share = 100.0 * (distance > args.threshold).mean()

    plt = pyplot()
    from matplotlib import colors
    # Orange (just beyond the threshold) to dark red (the top of the scale): visible on grey.
    cmap = colors.LinearSegmentedColormap.from_list("errors", ["#ffa500", "#ff0000", "#6e0000"])
    norm = colors.Normalize(args.threshold, args.max_distance)
    image, raster, lo, hi = render(args, vertices, shown, gt, distance, cmap, norm)
    view = "top view" if args.view == "top" else \
        f"azimuth {args.azimuth:g} deg, elevation {args.elevation:g} deg"
    title = ((args.title or os.path.basename(args.mesh)) +
             f": {len(shown):,} triangles, {view}\n"
             f"{share:.1f} % of {total:,} ground-truth points farther than "
             f"{100 * args.threshold:g} cm (x {x0:.1f}..{x1:.1f} m, y {y0:.1f}..{y1:.1f} m)" +
             (f", from {len(gt):,} of them" if len(gt) < total else ""))
    save_figure(args, plt, image, raster, lo, hi, cmap, norm, title)
    print(f"wrote {args.out}: {share:.2f} % of {len(gt)} ground-truth points farther than "
          f"{args.threshold:g} m from {len(shown)} triangles")


if __name__ == "__main__":
    main()
