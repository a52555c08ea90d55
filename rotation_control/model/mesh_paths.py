# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Mesh file names of a URDF resolved to absolute paths, so a third-party URDF loads unedited.

A URDF names its meshes as ``package://PKG/rest`` (ROS), ``file:///abs/path``, an absolute path,
or a path relative to the URDF's own folder. pinocchio and MuJoCo each resolve these their own
way (pinocchio from package directories it is given, MuJoCo from one mesh folder, stripping the
rest of the path), so the core resolves every ``<mesh filename=...>`` once, here, and hands both
the same text with absolute paths. The file on disk is never changed.

``package://PKG`` is looked up, in order, in:

1. the robot config's ``package_dirs`` (folders, relative to the config's folder), each either
   the package folder itself (its name is PKG) or a folder holding PKG;
2. ``ROS_PACKAGE_PATH`` (``:``-separated), with the same two readings;
3. ``<prefix>/share/PKG`` for each prefix of ``AMENT_PREFIX_PATH`` (a sourced ROS 2);
4. the Python environment: ``<sys.prefix>/share/PKG`` and ``cmeel.prefix/share/PKG`` in each
   site-packages folder (description packages shipped as pip wheels, e.g. example-robot-data);
5. the URDF's own folder and its ancestors: an ancestor named PKG, or one holding PKG (a
   description package shipped as a folder tree: ``PKG/urdf/robot.urdf`` next to ``PKG/meshes``).

The robot config's ``urdf`` may be a ``package://`` URI too, found the same way.
"""
import os
import re
import site
import sys
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path

from rotation_control.errors import ModelError

_PACKAGE = re.compile(r'^package://([^/]+)/(.*)$')


def package_roots(package: str, urdf_dir: str | Path,
                  package_dirs: Sequence[str | Path] = ()) -> list[Path]:
    """Candidate folders of ROS package `package`, in search order (module docstring)."""
    roots: list[Path] = []
    for given in [*package_dirs, *os.environ.get('ROS_PACKAGE_PATH', '').split(os.pathsep)]:
        if given:
            base = Path(given)
            roots += [base] if base.name == package else [base / package]
    for prefix in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep):
        if prefix:
            roots.append(Path(prefix) / 'share' / package)
    prefixes = [Path(sys.prefix)] + [Path(p) / 'cmeel.prefix' for p in _site_packages()]
    roots += [prefix / 'share' / package for prefix in prefixes]
    for folder in [Path(urdf_dir).resolve(), *Path(urdf_dir).resolve().parents]:
        roots += [folder] if folder.name == package else [folder / package]
    return roots


def _site_packages() -> list[str]:
    """This interpreter's site-packages folders (the virtual environment's first)."""
    folders = [p for p in sys.path if p.endswith('site-packages')]
    try:
        folders += site.getsitepackages()
    except AttributeError:   # some embedded interpreters
        pass
    return list(dict.fromkeys(folders))


def resolve_uri(uri: str, urdf_dir: str | Path, package_dirs: Sequence[str | Path] = ()) -> Path:
    """Absolute path of a URDF mesh reference, or a ModelError naming where it was looked for.

    Args:
        uri: the ``filename`` attribute of a ``<mesh>``.
        urdf_dir: folder of the URDF file (relative paths are relative to it).
        package_dirs: extra folders to find ``package://`` packages in (see the module docstring).
    """
    match = _PACKAGE.match(uri)
    if match:
        package, rest = match.groups()
        tried = [root / rest for root in package_roots(package, urdf_dir, package_dirs)]
        for path in tried:
            if path.is_file():
                return path.resolve()
        raise ModelError(
            f"mesh '{uri}': package '{package}' was not found with that file; looked in "
            f"{', '.join(str(p.parent) for p in tried[:6])}{' ...' if len(tried) > 6 else ''}; "
            "name the folder that holds the package (or the package folder itself) in the robot "
            "config's package_dirs, or in ROS_PACKAGE_PATH")
    path = Path(uri[len('file://'):] if uri.startswith('file://') else uri)
    if not path.is_absolute():
        path = Path(urdf_dir) / path
    if not path.is_file():
        raise ModelError(f"mesh '{uri}' not found (looked for {path}); a relative mesh path is "
                         "read from the URDF's folder")
    return path.resolve()


def resolved_urdf_text(urdf_text: str, urdf_dir: str | Path,
                       package_dirs: Sequence[str | Path] = ()) -> str:
    """`urdf_text` with every ``<mesh filename>`` an absolute path.

    The text is unchanged when the URDF has no meshes. Raises ModelError for a collision mesh that
    cannot be found; a visual mesh that cannot be found is left as it is (neither pinocchio's
    collision model nor MuJoCo, which drops visuals, reads it).
    """
    if '<mesh' not in urdf_text:
        return urdf_text
    try:
        root = ET.fromstring(urdf_text)
    except ET.ParseError as exc:
        raise ModelError(f'the URDF does not parse as XML: {exc}') from exc
    for link in root.iter('link'):
        for kind in ('collision', 'visual'):
            for element in link.findall(kind):
                for mesh in element.iter('mesh'):
                    uri = mesh.get('filename')
                    if not uri:
                        continue
                    try:
                        mesh.set('filename', str(resolve_uri(uri, urdf_dir, package_dirs)))
                    except ModelError as exc:
                        if kind == 'collision':
                            raise ModelError(f"link '{link.get('name')}': {exc}") from None
    return ET.tostring(root, encoding='unicode')
