"""Every default of the ParaView proxies (Plugin/Mesh2Fab.xml) is the filter's own.

The XML repeats each property's default for the Properties panel; a default
changed in a filter but not in the XML would make a ParaView user's result
differ from a Python or command-line user's. Each proxy's class is made from
the Python package and every single-valued property's default compared with
what the filter's getter returns.

    python3 test_plugin_defaults.py Plugin/Mesh2Fab.xml
"""
import math
import sys
import xml.etree.ElementTree as ElementTree

import mesh2fab

tree = ElementTree.parse(sys.argv[1])
checked, mismatches = 0, []
for proxy in tree.getroot().iter():
    if proxy.tag not in ("SourceProxy", "WriterProxy"):
        continue
    cls = proxy.get("class")
    assert hasattr(mesh2fab, cls), "the package has no %s" % cls
    instance = getattr(mesh2fab, cls)()
    for prop in proxy:
        if prop.tag not in ("IntVectorProperty", "DoubleVectorProperty", "StringVectorProperty"):
            continue
        command, default = prop.get("command"), prop.get("default_values")
        if default is None or not command or not command.startswith("Set") or prop.get("number_of_elements") != "1":
            continue
        getter = getattr(instance, "Get" + command[3:], None)
        assert getter is not None, "%s has no Get%s for %s" % (cls, command[3:], prop.get("name"))
        value = getter()
        if prop.tag == "StringVectorProperty":
            same = (value or "") == default
        elif prop.tag == "IntVectorProperty":
            same = int(value) == int(default)
        else:
            same = math.isclose(float(value), float(default), rel_tol=1e-9, abs_tol=1e-12)
        checked += 1
        if not same:
            mismatches.append("%s.%s: XML %s, filter %s" % (cls, prop.get("name"), default, value))
assert not mismatches, "defaults that differ:\n  " + "\n  ".join(mismatches)
assert checked > 80, "only %d defaults compared" % checked
print("%d proxy defaults agree with the filters'" % checked)
