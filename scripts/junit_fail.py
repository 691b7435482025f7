#!/usr/bin/env python3
"""Writes a JUnit XML file with one failed test case, for a step of the test run that broke before
it could report (a test target that did not build, a fuzz harness that did not run):
junit_fail.py OUT.xml SUITE CASE LOGFILE."""
import sys
from xml.sax.saxutils import escape

out, suite, case, log = sys.argv[1:5]
try:
    lines = [l for l in open(log, errors='replace') if 'error' in l.lower()][:40]
except OSError:
    lines = ['log %s missing' % log]
with open(out, 'w') as f:
    f.write('<?xml version="1.0"?>\n<testsuite name="%s" tests="1">\n' % escape(suite))
    f.write('  <testcase classname="%s" name="%s">' % (escape(suite), escape(case)))
    f.write('<failure message="%s did not complete">%s</failure>' % (escape(case), escape(''.join(lines))))
    f.write('</testcase>\n</testsuite>\n')
