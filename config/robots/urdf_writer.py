"""URDF text for the robots' generate_urdf.py scripts: solid-box links and revolute/fixed joints.

Shared by kid/ and adult/ so that both URDFs are written the same way. A script imports
`link`, `joint`, `f`, `vec`, `out` and `total_mass`, appends its robot and prints `out`.
"""

out = []
total_mass = [0.0]


def box_inertia(m, sx, sy, sz):
    return (m * (sy * sy + sz * sz) / 12.0, m * (sx * sx + sz * sz) / 12.0,
            m * (sx * sx + sy * sy) / 12.0)


def f(v):
    s = "%.6g" % v
    return "0" if s in ("-0", "0") else s


def vec(v):
    return " ".join(f(x) for x in v)


def link(name, mass=None, com=(0, 0, 0), ibox=None, collisions=(), comment=None):
    if comment:
        out.append("  <!-- %s -->" % comment)
    out.append('  <link name="%s">' % name)
    if mass is not None:
        ixx, iyy, izz = box_inertia(mass, *ibox)
        total_mass[0] += mass
        out.append("    <inertial>")
        out.append('      <origin xyz="%s" rpy="0 0 0"/>' % vec(com))
        out.append('      <mass value="%s"/>' % f(mass))
        out.append('      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>' %
                   (f(ixx), f(iyy), f(izz)))
        out.append("    </inertial>")
    for (xyz, size) in collisions:
        out.append("    <collision>")
        out.append('      <origin xyz="%s" rpy="0 0 0"/>' % vec(xyz))
        out.append('      <geometry><box size="%s"/></geometry>' % vec(size))
        out.append("    </collision>")
    out.append("  </link>")


def joint(name, kind, parent, child, xyz, axis=None, lim=None, effort=None, vel=None):
    """lim: (lower, upper) with effort= and vel=, or (lower, upper, effort, velocity)."""
    out.append('  <joint name="%s" type="%s">' % (name, kind))
    out.append('    <parent link="%s"/>' % parent)
    out.append('    <child link="%s"/>' % child)
    out.append('    <origin xyz="%s" rpy="0 0 0"/>' % vec(xyz))
    if axis is not None:
        out.append('    <axis xyz="%s"/>' % vec(axis))
    if lim is not None:
        values = tuple(lim) if len(lim) == 4 else (lim[0], lim[1], effort, vel)
        out.append('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>' %
                   tuple(f(x) for x in values))
    out.append("  </joint>")
