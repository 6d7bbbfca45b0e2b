"""3D pictures of a pack and of a label image, rendered offscreen by ParaView (the paper's Figs. 4,
5 and 10). Run with pvbatch under a virtual X server (Debian 12's ParaView needs one):

  xvfb-run -a pvbatch scripts/render-3d.py pack  PACK.csv  OUT.png [TITLE]
  xvfb-run -a pvbatch scripts/render-3d.py image LABELS.tif OUT.png [TITLE] [CROP_VOXELS]

`pack` draws every grain as a sphere of its radius, coloured by radius, inside the outline of the
pack's `# box`; `image` draws the solid phases of a label image (grain grey, cement dark, clay
ochre; the pore space is left empty) as iso-surfaces of each phase, of the central CROP_VOXELS
(default 120, the paper's 0.6 mm at 5 µm) in x and y and the whole height. Both have axes in mm.
The pack and the image are read with the sedrock Python package (PYTHONPATH=build/python, or the
installed package); `bash scripts/install-deps.sh --pictures` installs ParaView and xvfb.
"""
import os
import sys

import numpy as np
from paraview import simple as pv
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData

import sedrock

SIZE = [1100, 1000]


def fail(msg):
    print("render-3d: " + msg, file=sys.stderr)
    sys.exit(2)


def producer(data):
    tp = pv.PVTrivialProducer()
    tp.GetClientSideObject().SetOutput(data)
    tp.UpdatePipeline()
    return tp


def new_view():
    view = pv.CreateView("RenderView")
    view.ViewSize = SIZE
    view.Background = [1, 1, 1]
    try:  # ParaView 5.10+: the background is a palette choice unless told otherwise
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.OrientationAxesVisibility = 1
    view.OrientationAxesLabelColor = [0, 0, 0]
    return view


def axes_grid(display, title_x="x (mm)", title_y="y (mm)", title_z="z (mm)"):
    g = display.DataAxesGrid
    g.GridAxesVisibility = 1
    g.XTitle, g.YTitle, g.ZTitle = title_x, title_y, title_z
    for a in ("X", "Y", "Z"):
        setattr(g, a + "TitleColor", [0, 0, 0])
        setattr(g, a + "LabelColor", [0, 0, 0])
    g.GridColor = [0.3, 0.3, 0.3]


def title(view, text):
    t = pv.Text(Text=text)
    d = pv.Show(t, view)
    d.Color = [0, 0, 0]
    d.FontSize = 22
    d.WindowLocation = "Upper Center"


def z_up_camera(view, bounds, elevation=0.55):
    """Look at the bounds' centre from the front right, a little above, z pointing up."""
    c = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2]
    diag = ((bounds[1] - bounds[0]) ** 2 + (bounds[3] - bounds[2]) ** 2 + (bounds[5] - bounds[4]) ** 2) ** 0.5
    d = np.array([1.0, -1.35, elevation])
    d *= 1.9 * diag / np.linalg.norm(d)
    view.CameraFocalPoint = c
    view.CameraPosition = [c[0] + d[0], c[1] + d[1], c[2] + d[2]]
    view.CameraViewUp = [0, 0, 1]
    view.CameraViewAngle = 30


def save(view, out):
    view.CameraParallelProjection = 0
    pv.Render(view)
    tmp = out + ".tmp.png"
    pv.SaveScreenshot(tmp, view, ImageResolution=SIZE)
    os.replace(tmp, out)  # nothing half-written under the final name
    print("wrote", out)


def render_pack(path, out, text):
    pack = sedrock.read_pack(path)
    if len(pack.radii) == 0:
        fail(path + ": the pack has no grains")
    poly = vtkPolyData()
    pts = vtkPoints()
    pts.SetData(numpy_support.numpy_to_vtk(np.ascontiguousarray(pack.positions * 1e3), deep=True))
    poly.SetPoints(pts)
    r = numpy_support.numpy_to_vtk(np.ascontiguousarray(pack.radii * 1e3), deep=True)
    r.SetName("radius_mm")
    poly.GetPointData().AddArray(r)
    src = producer(poly)
    view = new_view()
    glyph = pv.Glyph(Input=src, GlyphType="Sphere")
    glyph.OrientationArray = ["POINTS", "No orientation array"]
    glyph.ScaleArray = ["POINTS", "radius_mm"]
    glyph.ScaleFactor = 2.0  # the unit sphere source has diameter 1
    glyph.GlyphMode = "All Points"
    glyph.GlyphType.ThetaResolution = 16
    glyph.GlyphType.PhiResolution = 12
    d = pv.Show(glyph, view)
    pv.ColorBy(d, ("POINTS", "radius_mm"))
    lut = pv.GetColorTransferFunction("radius_mm")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(float(pack.radii.min() * 1e3), float(pack.radii.max() * 1e3))
    bar = pv.GetScalarBar(lut, view)
    bar.Title = "grain radius (mm)"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.Visibility = 1
    if pack.box is not None:
        x0, x1, y0, y1, z0, z1 = (float(v) * 1e3 for v in pack.box)
        box = pv.Box(XLength=x1 - x0, YLength=y1 - y0, ZLength=z1 - z0,
                     Center=[(x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2])
        bd = pv.Show(box, view)
        bd.Representation = "Outline"
        bd.AmbientColor = bd.DiffuseColor = [0, 0, 0]
        axes_grid(bd)
    else:
        axes_grid(d)
    title(view, text or "%d grains (%s)" % (len(pack.radii), os.path.basename(path)))
    if pack.box is not None:
        bounds = [x0, x1, y0, y1, z0, z1]
        bounds[5] = min(z1, float((pack.positions[:, 2] + pack.radii).max() * 1e3))  # the bed, not the empty box above
    else:
        lo = (pack.positions - pack.radii[:, None]).min(axis=0) * 1e3
        hi = (pack.positions + pack.radii[:, None]).max(axis=0) * 1e3
        bounds = [lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]]
    z_up_camera(view, bounds, 0.45)
    save(view, out)


def render_image(path, out, text, crop):
    labels, voxel_m, origin_m = sedrock.read_labels(path)  # [z, y, x]
    nz, ny, nx = labels.shape
    cx, cy = min(crop, nx), min(crop, ny)
    x0, y0 = (nx - cx) // 2, (ny - cy) // 2
    sub = labels[:, y0:y0 + cy, x0:x0 + cx]
    # One point a voxel centre, padded by a layer of pore so that every solid is a closed surface.
    pad = np.pad(sub, 1, constant_values=0)
    img = vtkImageData()
    img.SetDimensions(pad.shape[2], pad.shape[1], pad.shape[0])
    h = voxel_m * 1e3
    img.SetSpacing(h, h, h)
    img.SetOrigin(origin_m[0] * 1e3 + (x0 - 0.5) * h, origin_m[1] * 1e3 + (y0 - 0.5) * h,
                  origin_m[2] * 1e3 - 0.5 * h)
    phases = [(1, "grain", [0.62, 0.62, 0.62]), (2, "cement", [0.12, 0.12, 0.12]), (3, "clay", [0.80, 0.55, 0.16])]
    present = []
    for value, name, colour in phases:
        if not (sub == value).any():
            continue
        a = numpy_support.numpy_to_vtk((pad == value).astype(np.float32).ravel(), deep=True)
        a.SetName(name)
        img.GetPointData().AddArray(a)
        present.append((name, colour))
    if not present:
        fail(path + ": the image has no solid voxels in the crop")
    src = producer(img)
    view = new_view()
    first = None
    for name, colour in present:
        c = pv.Contour(Input=src, ContourBy=["POINTS", name], Isosurfaces=[0.5], ComputeScalars=0)
        d = pv.Show(c, view)
        d.ColorArrayName = [None, ""]
        d.AmbientColor = d.DiffuseColor = colour
        first = first or d
    outline = pv.Outline(Input=src)
    od = pv.Show(outline, view)
    od.AmbientColor = od.DiffuseColor = [0, 0, 0]
    axes_grid(od)
    legend = ", ".join("%s %s" % (n, {"grain": "grey", "cement": "dark", "clay": "ochre"}[n]) for n, _ in present)
    porosity = float((sub == 0).mean())
    title(view, (text or os.path.basename(path)) +
          "\n%d x %d x %d voxels of %.3g µm, porosity %.1f%%; %s, pore empty" %
          (cx, cy, nz, voxel_m * 1e6, 100 * porosity, legend))
    z_up_camera(view, img.GetBounds())
    save(view, out)


def main(argv):
    if len(argv) < 3 or argv[0] not in ("pack", "image"):
        fail("usage: render-3d.py pack PACK.csv OUT.png [TITLE] | image LABELS.tif OUT.png [TITLE] [CROP_VOXELS]")
    kind, path, out = argv[0], argv[1], argv[2]
    text = argv[3] if len(argv) > 3 else ""
    if not os.path.isfile(path):
        fail(path + ": no such file")
    try:
        if kind == "pack":
            render_pack(path, out, text)
        else:
            crop = int(argv[4]) if len(argv) > 4 else 120
            if crop < 2:
                fail("CROP_VOXELS must be at least 2")
            render_image(path, out, text, crop)
    except sedrock.InputError as e:
        fail(str(e))


main(sys.argv[1:])
