#!/usr/bin/env python3
"""Counts test cases in catkin's JUnit result files and prints one closing line.

Exits non-zero when a test failed or errored, or when no test ran at all.
"""
import os
import sys
import xml.etree.ElementTree as ET


def main(results_dir):
    passed = failed = skipped = 0
    files = 0
    for root, _dirs, names in os.walk(results_dir):
        for name in names:
            if not name.endswith('.xml'):
                continue
            files += 1
            path = os.path.join(root, name)
            try:
                tree = ET.parse(path)
            except ET.ParseError as e:
                print('%s: unreadable result file: %s' % (path, e))
                failed += 1
                continue
            for case in tree.iter('testcase'):
                if case.find('failure') is not None or case.find('error') is not None:
                    failed += 1
                elif case.find('skipped') is not None or case.get('status') == 'notrun':
                    skipped += 1
                else:
                    passed += 1
    print('lm_nav tests: %d result files' % files)
    print('%d passed, %d failed, %d skipped' % (passed, failed, skipped))
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == '__main__':
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else '.'))
