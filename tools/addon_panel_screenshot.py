"""Screenshot of the add-on in a real Blender window (run under Xvfb), for docs/ and the README.

    BLENDER_USER_SCRIPTS=$PWD/build/blender xvfb-run -a -s "-screen 0 1600x1000x24" \
        blender --factory-startup --enable-event-simulate --window-geometry 0 0 1600 1000 \
        --addons sphere_meshes --python tools/addon_panel_screenshot.py -- docs/panel.png
    ... blender ... --python tools/addon_panel_screenshot.py -- docs/extension.png --extension ZIP

Rigs the bundled elephant, opens the sidebar on the "Sphere Meshes" tab (simulated Ctrl+Wheel:
Blender 3.4 has no API to pick a tab), saves the screenshot and quits. With --extension, the zip
is first installed as an artist installs it (tests/addon/run_installed.py), and the Properties
editor shows the add-on's entry in Preferences > Add-ons instead. With SPHEREMESH_XVFB_SCREEN
naming Xvfb's screen file (`Xvfb -fbdir`), the picture is taken from there.
"""
import argparse
import math
import os
import pathlib
import sys
import tempfile

REPOSITORY = pathlib.Path(__file__).resolve().parents[1]
sys.path[:0] = [str(REPOSITORY / "tests" / "addon"), str(REPOSITORY / "tools")]
import blender_scene  # noqa: E402
import bpy  # noqa: E402
import run_installed  # noqa: E402
import xwd_to_png  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("output", type=pathlib.Path, nargs="?", default=REPOSITORY / "docs" / "panel.png")
parser.add_argument("--extension", type=pathlib.Path, help="install this extension zip first")
ARGUMENTS = parser.parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
OUTPUT = ARGUMENTS.output
TAB = "Sphere Meshes"


def rigged_elephant():
    blender_scene.require_addon()
    blender_scene.empty_scene()
    elephant = blender_scene.load_mesh(blender_scene.BUNDLED_ELEPHANT, name="elephant")
    elephant.rotation_euler.x = math.pi / 2
    bpy.ops.sphere_meshes.approximate(spheres=45)
    bpy.ops.sphere_meshes.build_rig()
    settings = elephant.sphere_meshes
    settings.boundary_resolution = 64
    settings.show_boundary = True
    # The spheres sit inside the mesh: hide it and make a sphere handle active (the panel
    # shows the session of the mesh a handle belongs to; a hidden object cannot be active).
    elephant.hide_set(True)
    blender_scene.make_active(blender_scene.sphere_handles(elephant)[0])


def view3d():
    window = bpy.context.window_manager.windows[0]
    area = next(a for a in window.screen.areas if a.type == "VIEW_3D")
    sidebar = next(r for r in area.regions if r.type == "UI")
    return window, area, sidebar


def open_sidebar():
    window, area, _ = view3d()
    space = area.spaces.active
    space.show_region_ui = True
    space.shading.color_type = "MATERIAL"
    with bpy.context.temp_override(window=window, area=area,
                                   region=next(r for r in area.regions if r.type == "WINDOW")):
        bpy.ops.view3d.view_axis(type="FRONT")
        bpy.ops.view3d.view_all()
    return 1.0


def sidebar_centre():
    """A point on the sidebar's first panel: with region overlap, the sidebar's empty part
    passes events through to the viewport behind it."""
    window, _, sidebar = view3d()
    return window, sidebar.x + sidebar.width // 2, sidebar.y + sidebar.height - 40


def hover_sidebar():
    window, x, y = sidebar_centre()
    window.event_simulate(type="MOUSEMOVE", value="NOTHING", x=x, y=y)


def next_tab():
    """Ctrl+Wheel-down over the sidebar: the next tab (Item, Tool, View, then ours). Ctrl is
    pressed and released around each step, as a user would."""
    window, x, y = sidebar_centre()
    window.event_simulate(type="LEFT_CTRL", value="PRESS", x=x, y=y)
    window.event_simulate(type="WHEELDOWNMOUSE", value="PRESS", x=x, y=y, ctrl=True)
    window.event_simulate(type="LEFT_CTRL", value="RELEASE", x=x, y=y)


def show_addon_preferences():
    """The Properties editor becomes Preferences > Add-ons, filtered to this add-on."""
    window = bpy.context.window_manager.windows[0]
    area = next(a for a in window.screen.areas if a.type == "PROPERTIES")
    area.type = "PREFERENCES"
    bpy.context.preferences.active_section = "ADDONS"
    bpy.context.window_manager.addon_search = "Sphere"
    package = blender_scene.addon_module("native").__package__
    bpy.ops.preferences.addon_expand(module=package)
    # Widen the right-hand column, so the entry is readable: drag its border 400 px left.
    view = next(a for a in window.screen.areas if a.type == "VIEW_3D")
    with bpy.context.temp_override(window=window, area=view):
        bpy.ops.screen.area_move(x=view.x + view.width, y=area.y + area.height // 2, delta=-400)


def screenshot():
    window, area, _ = view3d()
    OUTPUT.parent.mkdir(parents=True, exist_ok=True)
    xvfb_screen = os.environ.get("SPHEREMESH_XVFB_SCREEN")
    if xvfb_screen:  # Blender 4.x reads a black front buffer back from Mesa on Xvfb
        xwd_to_png.write_png(OUTPUT, xwd_to_png.read_xwd(xvfb_screen))
    else:
        with bpy.context.temp_override(window=window, area=area):
            bpy.ops.screen.screenshot(filepath=str(OUTPUT))
    print(f"addon_panel_screenshot: wrote {OUTPUT}")
    bpy.ops.wm.quit_blender()


bpy.context.preferences.view.show_splash = False  # read after start-up scripts have run
if ARGUMENTS.extension:
    run_installed.install_extension(bpy, ARGUMENTS.extension.resolve(), pathlib.Path(tempfile.mkdtemp()))
    show_addon_preferences()
rigged_elephant()
bpy.app.timers.register(open_sidebar, first_interval=1.0)
# The pointer first, so that the sidebar is the active region when the wheel steps arrive;
# steps half a second apart.
bpy.app.timers.register(hover_sidebar, first_interval=2.5)
for step in range(3):
    bpy.app.timers.register(next_tab, first_interval=3.5 + 0.5 * step)
bpy.app.timers.register(screenshot, first_interval=6.0)
