#!/usr/bin/env python3
"""Writes the synthetic serial chains tests/arms/chain9.urdf and chain12.urdf: arms of 9 and 12
joints for the any-robot tests (tests/python/test_arms.py) and the speed-by-size benchmark
(benches/sizes.py).

    python3 tests/arms/chain.py
"""

import pathlib

HERE = pathlib.Path(__file__).resolve().parent


def chain_urdf(n):
    """A serial chain of n revolute joints on a 150 kg satellite: axes z, y, y, z, y, z, ..., links
    of 1.8/n m and 24/n kg (thin cylinders of radius 5 cm), a 5 cm lateral offset at every other
    joint (no two axes stay aligned), limits ±2.9 rad, a massless flange at the tip."""
    length, mass, r = 1.8 / n, 24.0 / n, 0.05
    ixx = mass * (3 * r * r + length * length) / 12
    izz = mass * r * r / 2
    axes = ["0 0 1"] + [("0 1 0" if i % 3 != 2 else "0 0 1") for i in range(n - 1)]
    parts = [f'<robot name="chain{n}">',
             '<link name="satellite"><inertial><origin xyz="0 0 0"/><mass value="150"/>'
             '<inertia ixx="12" ixy="0" ixz="0" iyy="14" iyz="0" izz="10"/></inertial></link>']
    parent = "satellite"
    for i in range(n):
        origin = "0.1 0.05 0.6" if i == 0 else f"0 {0.05 if i % 2 else 0} {length}"
        parts.append(
            f'<link name="link{i + 1}"><inertial><origin xyz="0 0 {length / 2}"/><mass value="{mass}"/>'
            f'<inertia ixx="{ixx}" ixy="0" ixz="0" iyy="{ixx}" iyz="0" izz="{izz}"/></inertial></link>'
            f'<joint name="joint{i + 1}" type="revolute"><parent link="{parent}"/><child link="link{i + 1}"/>'
            f'<origin xyz="{origin}" rpy="0 0 0"/><axis xyz="{axes[i]}"/>'
            f'<limit lower="-2.9" upper="2.9" effort="100" velocity="2"/></joint>')
        parent = f"link{i + 1}"
    parts.append(f'<link name="flange"/><joint name="flange_mount" type="fixed"><parent link="{parent}"/>'
                 f'<child link="flange"/><origin xyz="0 0 {length}" rpy="0 0 0"/></joint></robot>')
    return "\n".join(parts) + "\n"


def main():
    for n in (9, 12):
        (HERE / f"chain{n}.urdf").write_text(chain_urdf(n))


if __name__ == "__main__":
    main()
