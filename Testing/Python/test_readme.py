"""The Python examples of README.md run as shown, from the source folder."""
import os
import re
import sys

root = sys.argv[1]
text = open(os.path.join(root, "README.md")).read()
blocks = re.findall(r"```python\n(.*?)```", text, re.S)
assert blocks, "README.md has no Python example"
os.chdir(root)
for number, block in enumerate(blocks, 1):
    print("--- README example %d" % number)
    exec(compile(block, "README.md example %d" % number, "exec"), {})
print("README examples ok:", len(blocks))
