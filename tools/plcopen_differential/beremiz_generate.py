# Beremiz's own PLCopen -> ST generator, run outside its IDE: PLCControler opens the project and
# GenerateProgram writes the ST that matiec compiles (what Beremiz's build does before iec2c).
# Usage: python3 beremiz_generate.py BEREMIZ_CHECKOUT plc.xml out.st
# GUI-only modules missing here are stood in for by Beremiz's own fake_wx.FakeModule.
import builtins
import sys

sys.path.insert(0, sys.argv[1])
builtins.__dict__['_'] = lambda s: s
import fake_wx  # noqa: E402  (Beremiz's tests/tools)

for attempt in range(40):
    try:
        from ProjectController import ProjectController  # noqa: F401
        break
    except ModuleNotFoundError as e:
        sys.modules[e.name] = fake_wx.FakeModule(e.name, [])
from PLCControler import PLCControler  # noqa: E402

c = PLCControler()
err = c.OpenXMLFile(sys.argv[2])
if err:
    print("open:", err)
    sys.exit(2)
print("generate:", c.GenerateProgram(sys.argv[3]))
