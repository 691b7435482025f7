#!/usr/bin/env python3
"""Runs `catkin_lint -W2 --strict` on each package directory given and writes one JUnit test case per
package to the XML file named first, so lint results are counted with the other tests."""
import subprocess
import sys
from xml.sax.saxutils import escape


def main(out, packages):
    cases = []
    for pkg in packages:
        name = pkg.rstrip('/').split('/')[-1]
        proc = subprocess.run(['catkin_lint', '-W2', '--strict', pkg], capture_output=True, text=True)
        text = (proc.stdout + proc.stderr).strip()
        if proc.returncode == 0:
            cases.append(f'  <testcase classname="catkin_lint" name="{name}"/>')
        else:
            print(f'catkin_lint {name}:\n{text}')
            cases.append(f'  <testcase classname="catkin_lint" name="{name}">'
                         f'<failure message="catkin_lint">{escape(text)}</failure></testcase>')
    with open(out, 'w') as f:
        f.write(f'<?xml version="1.0"?>\n<testsuite name="catkin_lint" tests="{len(cases)}">\n')
        f.write('\n'.join(cases) + '\n</testsuite>\n')


if __name__ == '__main__':
    main(sys.argv[1], sys.argv[2:])
