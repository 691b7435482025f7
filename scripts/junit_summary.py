#!/usr/bin/env python3
"""Counts test cases in every JUnit XML file under a directory and prints one line
`N passed, M failed` (skipped cases are reported but count as neither). Exits non-zero when any
case failed or errored, when a file cannot be read, or when nothing ran."""
import pathlib
import sys
import xml.etree.ElementTree as ET


def main(root):
    passed = failed = skipped = 0
    failures = []
    files = sorted(pathlib.Path(root).rglob('*.xml'))
    for path in files:
        try:
            tree = ET.parse(path)
        except ET.ParseError as err:
            failed += 1
            failures.append(f'{path}: unreadable JUnit XML ({err})')
            continue
        for case in tree.getroot().iter('testcase'):
            name = f"{path.parent.name}/{case.get('classname', '')}.{case.get('name', '')}"
            if case.find('failure') is not None or case.find('error') is not None:
                failed += 1
                failures.append(name)
            elif case.find('skipped') is not None:
                skipped += 1
            else:
                passed += 1
    for name in failures:
        print(f'FAILED: {name}')
    if skipped:
        print(f'({skipped} skipped)')
    print(f'{passed} passed, {failed} failed')
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == '__main__':
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else 'build/test_results'))
