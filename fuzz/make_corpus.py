"""Write the committed seed corpus of the fuzz targets (run from the repository root after
`cargo build --release --lib`, or with INVSIM_LIB naming another build's libinvsim.so): FMU
states serialized by the real library, the committed model
descriptions, the example cases and CSV inputs, and small archives (valid, path traversal,
symbolic link, over-size)."""
import ctypes, io, os, shutil, stat, zipfile, re

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
corpus = os.path.join(root, "fuzz", "corpus")


def put(target, name, data):
    d = os.path.join(corpus, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


# FMU states: first byte = mode (bit 0: the target appends the checksum, bit 1: NpsAuv).
lib = ctypes.CDLL(os.environ.get("INVSIM_LIB", os.path.join(root, "target", "release", "libinvsim.so")))
lib.fmi2Instantiate.restype = ctypes.c_void_p
for c in ("fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode",
          "fmi2DoStep", "fmi2GetFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate",
          "fmi2FreeFMUstate", "fmi2FreeInstance"):
    getattr(lib, c).argtypes = [ctypes.c_void_p] + [ctypes.c_void_p] * 0
lib.fmi2SetupExperiment.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_double, ctypes.c_double,
                                    ctypes.c_int, ctypes.c_double]
lib.fmi2DoStep.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
lib.fmi2GetFMUstate.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_void_p)]
lib.fmi2FreeFMUstate.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_void_p)]
lib.fmi2SerializedFMUstateSize.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.POINTER(ctypes.c_size_t)]
lib.fmi2SerializeFMUstate.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_size_t]
lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                                ctypes.c_void_p, ctypes.c_int, ctypes.c_int]
for mode, model in ((0, "NpsAuvInverse"), (2, "NpsAuv")):
    xml = open(os.path.join(root, "modelDescription", model + ".xml")).read()
    guid = re.search(r'guid="([^"]+)"', xml).group(1).encode()
    c = lib.fmi2Instantiate(b"seed", 1, guid, None, None, 0, 0)
    for k, steps in enumerate((0, 3)):
        if k == 0:
            lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0)
            lib.fmi2EnterInitializationMode(c)
            lib.fmi2ExitInitializationMode(c)
        for j in range(steps):
            lib.fmi2DoStep(c, 0.1 * j, 0.1, 1)
        st = ctypes.c_void_p()
        lib.fmi2GetFMUstate(c, ctypes.byref(st))
        n = ctypes.c_size_t()
        lib.fmi2SerializedFMUstateSize(c, st, ctypes.byref(n))
        buf = ctypes.create_string_buffer(n.value)
        lib.fmi2SerializeFMUstate(c, st, buf, n.value)
        lib.fmi2FreeFMUstate(c, ctypes.byref(st))
        b = buf.raw
        put("fmu_state", f"{model}-{k}", bytes([mode]) + b)
        put("fmu_state", f"{model}-{k}-nosum", bytes([mode | 1]) + b[:-8])
    lib.fmi2FreeInstance(c)

for f in sorted(x for x in os.listdir(os.path.join(root, "modelDescription")) if x.endswith(".xml")):
    shutil.copy(os.path.join(root, "modelDescription", f), os.path.join(corpus, "model_description", f)) \
        if os.path.isdir(os.path.join(corpus, "model_description")) else put(
            "model_description", f, open(os.path.join(root, "modelDescription", f), "rb").read())
for c_fmu in ("oscillator", "tank", "recharge"):
    put("model_description", f"{c_fmu}.xml", open(os.path.join(root, "tests", "c_fmu", f"{c_fmu}.xml"), "rb").read())
# FMI 3.0: ours, and one pythonfmu3 generated (examples/guidance/zigzag3.py).
for f in ("NpsAuv.xml", "NpsAuvInverse.xml"):
    put("model_description", "fmi3-" + f, open(os.path.join(root, "modelDescription", "fmi3", f), "rb").read())
put("model_description", "fmi3-pythonfmu3-zigzag.xml",
    open(os.path.join(root, "fuzz", "seeds", "fmi3-pythonfmu3-zigzag.xml"), "rb").read())

for f in os.listdir(os.path.join(root, "examples", "cases")):
    put("case_file", f, open(os.path.join(root, "examples", "cases", f), "rb").read())

put("csv_input", "turn_and_dive.csv", open(os.path.join(root, "examples", "turn_and_dive.csv"), "rb").read()[:4000])
put("csv_input", "small.csv", b"time,delta_r,n\n0,0,1000rpm\n1,0.1,1200\n# comment\n2,-0.1,1500\n")


def archive(entries, symlink=None):
    b = io.BytesIO()
    with zipfile.ZipFile(b, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in entries:
            z.writestr(name, data)
        if symlink:
            info = zipfile.ZipInfo(symlink[0])
            info.external_attr = (stat.S_IFLNK | 0o777) << 16
            z.writestr(info, symlink[1])
    return b.getvalue()


md = b'<fmiModelDescription fmiVersion="2.0" modelName="x" guid="{1}"/>'
put("fmu_archive", "valid.fmu", archive([("modelDescription.xml", md), ("binaries/linux64/x.so", b"\x7fELF"),
                                          ("resources/a/b.txt", b"hi")]))
put("fmu_archive", "traversal.fmu", archive([("../../evil.txt", b"x"), ("modelDescription.xml", md)]))
put("fmu_archive", "absolute.fmu", archive([("/tmp/evil.txt", b"x")]))
put("fmu_archive", "symlink.fmu", archive([("modelDescription.xml", md)], symlink=("link", "/etc/passwd")))
put("fmu_archive", "big.fmu", archive([("zeros.bin", b"\0" * (2 << 20))]))
