# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Every Python file of the package, its tests and launch files carries the licence header.

ament_copyright's check, without ament: the first lines name the copyright holder and the SPDX
identifier of the licence package.xml declares (the full text is in LICENSE).
"""
import re
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TREES = ('rotation_control', 'test', 'launch')
COPYRIGHT = re.compile(r'# Copyright (\d{4})(-\d{4})? rotation_control developers\n')


def _python_files():
    files = [ROOT / 'setup.py']
    for tree in TREES:
        files += sorted((ROOT / tree).rglob('*.py'))
    return files


def _licence():
    return ET.parse(ROOT / 'package.xml').getroot().findtext('license').strip()


def test_package_xml_licence_has_its_text_in_the_repository():
    assert _licence() == 'BSD-3-Clause'
    assert (ROOT / 'LICENSE').read_text().startswith('BSD 3-Clause License')


def test_every_python_file_carries_the_header():
    header = f'# SPDX-License-Identifier: {_licence()}\n'
    missing = []
    for path in _python_files():
        lines = path.read_text().splitlines(keepends=True)
        if lines and lines[0].startswith('#!'):
            lines = lines[1:]
        if len(lines) < 2 or not COPYRIGHT.fullmatch(lines[0]) or lines[1] != header:
            missing.append(str(path.relative_to(ROOT)))
    assert len(_python_files()) > 100   # the trees were found
    assert not missing, f'{len(missing)} files without the licence header: {missing}'
