"""A PyOpenGL program on OSMesa: a textured, mipmapped, lit scene.

Run with PYOPENGL_PLATFORM=osmesa; PyOpenGL then loads libOSMesa (and
libGLU) through ctypes, by name, so whichever libOSMesa the loader finds
first draws: Mesa's, or parvo's when its install is first on
LD_LIBRARY_PATH. The mipmaps come from gluBuild2DMipmaps (Mesa's libGLU,
running on that libOSMesa's GL), the camera from gluPerspective and
gluLookAt. Every GL call is checked: PyOpenGL's own error checking raises
on any GL error, and glGetError is asked after each step as well.

Usage: python scene.py OUTPUT. Prints GL_RENDERER and GL_VERSION; writes
the 320x240 RGBA picture to OUTPUT in the harness format of
crates/parvo-gl/tests/c/harness.h (one image, rows bottom first).
"""
import ctypes
import os
import struct
import sys

assert os.environ.get("PYOPENGL_PLATFORM") == "osmesa", "run with PYOPENGL_PLATFORM=osmesa"

from OpenGL import GL, GLU, osmesa  # noqa: E402

W, H = 320, 240


def check(where):
    error = GL.glGetError()
    if error != GL.GL_NO_ERROR:
        sys.exit("GL error 0x%04x after %s" % (error, where))


def texture_image(w, h):
    """A w x h RGB image: 8-texel checks of two colours.

    Neighbouring mipmap levels of it differ little, so a pixel where two
    implementations round λ to different levels differs little too (a thin
    grid would make every such pixel a difference of many levels).
    """
    rows = []
    for y in range(h):
        row = bytearray()
        for x in range(w):
            if ((x // 8) + (y // 8)) % 2:
                row += bytes((200, 60, 40))
            else:
                row += bytes((40, 110, 200))
        rows.append(bytes(row))
    return b"".join(rows)


def box(half):
    """A cube with a normal and texture coordinates per face."""
    faces = [
        ((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
        ((0, 0, -1), [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),
        ((1, 0, 0), [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)]),
        ((-1, 0, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
        ((0, 1, 0), [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)]),
        ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)]),
    ]
    st = [(0, 0), (1, 0), (1, 1), (0, 1)]
    GL.glBegin(GL.GL_QUADS)
    for normal, corners in faces:
        GL.glNormal3f(*normal)
        for (s, t), (x, y, z) in zip(st, corners):
            GL.glTexCoord2f(s, t)
            GL.glVertex3f(half * x, half * y, half * z)
    GL.glEnd()


def main():
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
    assert ctx, "OSMesaCreateContextExt failed"
    buf = (ctypes.c_ubyte * (W * H * 4))()
    made = osmesa.OSMesaMakeCurrent(ctx, ctypes.cast(buf, ctypes.c_void_p), GL.GL_UNSIGNED_BYTE, W, H)
    assert made, "OSMesaMakeCurrent failed"
    print("GL_RENDERER: %s" % GL.glGetString(GL.GL_RENDERER).decode())
    print("GL_VERSION: %s" % GL.glGetString(GL.GL_VERSION).decode())
    check("context")

    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    built = GLU.gluBuild2DMipmaps(GL.GL_TEXTURE_2D, GL.GL_RGB, 80, 48, GL.GL_RGB,
                                  GL.GL_UNSIGNED_BYTE, texture_image(80, 48))
    assert built == 0, "gluBuild2DMipmaps: %r" % built
    check("gluBuild2DMipmaps")
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR_MIPMAP_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_REPEAT)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_REPEAT)
    GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
    GL.glEnable(GL.GL_TEXTURE_2D)
    check("texture state")

    GL.glClearColor(0.1, 0.12, 0.18, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(50.0, W / H, 0.5, 40.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(2.2, 1.6, 3.4, 0.0, 0.2, 0.0, 0.0, 1.0, 0.0)
    check("camera")

    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.5, 1.0, 0.8, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, (1.0, 0.95, 0.85, 1.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.25, 0.25, 0.3, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 20.0)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_LIGHTING)
    check("lights")

    # A floor receding to the horizon: the texture repeats 12 times, so the
    # far rows take the smaller levels of the pyramid.
    GL.glBegin(GL.GL_QUADS)
    GL.glNormal3f(0.0, 1.0, 0.0)
    for (s, t), (x, z) in zip([(0, 0), (12, 0), (12, 12), (0, 12)],
                              [(-12, 12), (12, 12), (12, -12), (-12, -12)]):
        GL.glTexCoord2f(s, t)
        GL.glVertex3f(x, -0.6, z)
    GL.glEnd()
    check("floor")
    # The box floats a little above the floor: a face coplanar with it would
    # fight it for depth, pixel by pixel, differently in every renderer.
    GL.glPushMatrix()
    GL.glTranslatef(0.0, 0.2, 0.0)
    GL.glRotatef(25.0, 0.0, 1.0, 0.0)
    box(0.7)
    GL.glPopMatrix()
    check("box")

    GL.glFinish()
    check("glFinish")
    with open(sys.argv[1], "wb") as out:
        out.write(b"PVIM" + struct.pack("<5I", W, H, 4, W * 4, 0) + bytes(buf))
    osmesa.OSMesaDestroyContext(ctx)


if __name__ == "__main__":
    main()
