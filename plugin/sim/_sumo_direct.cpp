// roadload.sim._sumo_direct: libsumo's C++ functions called directly: one value of many
// vehicles per call, and SUMO's step with Python's GIL released.
//
// libsumo's Python getters (SWIG) read one value of one vehicle per call: the call itself
// (arguments parsed, the id converted to a std::string, a Python float built) costs about
// as much as SUMO's own lookup of the vehicle. This module calls the same C++ functions,
// libsumo::Vehicle::getSpeed(const std::string&) and its siblings (libsumo's public C++
// API, include/libsumo/Vehicle.h in the eclipse-sumo wheel), for a whole list of ids in
// one Python call, writing the values into a float64 buffer.
//
// It is not linked against SUMO. bind() finds the functions in the libsumo extension
// module that Python has already loaded (dlopen with RTLD_NOLOAD of its file, so the
// very same simulation), by their C++ names; a libsumo built without them (another
// C++ ABI, hidden symbols) makes bind() raise OSError and the adapter keeps SWIG's
// getters. SUMO's errors (an unknown vehicle) are raised as the exception class given to
// bind() (libsumo.TraCIException), with SUMO's message, as SWIG's getters raise them.
//
// read_lanes(ids, codes, pos) reads each vehicle's lane id (libsumo::Vehicle::getLaneID)
// and lane position, and writes the lane's code among the ids given to bind_lanes (the
// listener's lane index) instead of the id: no Python string per vehicle.
//
// step(t) calls libsumo::Simulation::step(double), what libsumo.simulationStep calls, but
// releases Python's GIL while SUMO computes (SWIG's wrapper holds it), so that another
// Python thread can run meanwhile (roadload.cli.run imports the report modules during a
// run). SUMO calls no Python in a step; no other thread may call libsumo meanwhile (the
// package's threads do not).
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <cxxabi.h>
#include <dlfcn.h>

#include <exception>
#include <string>
#include <typeinfo>
#include <unordered_map>
#include <vector>

namespace {

typedef double (*DoubleGetter)(const std::string&);
typedef void (*Step)(double);
typedef std::string (*StringGetter)(const std::string&);

std::vector<DoubleGetter> getters;
Step sumo_step = nullptr;  // libsumo::Simulation::step(double)
StringGetter lane_of = nullptr;  // libsumo::Vehicle::getLaneID
DoubleGetter lane_pos = nullptr;  // libsumo::Vehicle::getLanePosition
std::unordered_map<std::string, long long> lane_codes;  // lane id -> code (bind_lanes)
PyObject* sumo_error = nullptr;  // the exception class for SUMO's errors
PyObject* sumo_fatal = nullptr;  // ... and for libsumo::FatalTraCIError

// A writable C-contiguous buffer of at least n items of C type T (format one of formats).
template <typename T>
bool typed_buffer(PyObject* obj, Py_buffer* view, const char* formats, Py_ssize_t n,
                  const char* what) {
    if (PyObject_GetBuffer(obj, view, PyBUF_WRITABLE | PyBUF_FORMAT | PyBUF_C_CONTIGUOUS) < 0)
        return false;
    const char* f = view->format ? view->format : "B";
    if (*f == '<' || *f == '=' || *f == '@') ++f;
    bool ok = view->itemsize == static_cast<Py_ssize_t>(sizeof(T)) && f[0] && !f[1] &&
              std::string(formats).find(f[0]) != std::string::npos &&
              view->len >= n * static_cast<Py_ssize_t>(sizeof(T));
    if (!ok) {
        PyBuffer_Release(view);
        PyErr_Format(PyExc_ValueError, "%s must be a %s buffer of len(ids) values", what,
                     sizeof(T) == 8 && std::string(formats) == "d" ? "float64" : "int64");
    }
    return ok;
}

// ids is a list or tuple (else TypeError, and false).
bool check_ids(PyObject* ids) {
    if (PyList_Check(ids) || PyTuple_Check(ids)) return true;
    PyErr_SetString(PyExc_TypeError, "ids must be a list or tuple of str");
    return false;
}

// each(i, id) for every id of the list or tuple ids as a std::string; false with a Python
// error set where an id is not a str or SUMO raised (SUMO's message, as the exception
// class given to bind()).
template <typename Each>
bool for_each_id(PyObject* ids, Each each) {
    Py_ssize_t n = PySequence_Fast_GET_SIZE(ids);
    PyObject** items = PySequence_Fast_ITEMS(ids);
    std::string id;
    try {
        for (Py_ssize_t i = 0; i < n; ++i) {
            Py_ssize_t len;
            const char* s = PyUnicode_AsUTF8AndSize(items[i], &len);
            if (!s) return false;
            id.assign(s, static_cast<size_t>(len));
            each(i, id);
        }
    } catch (const std::exception& e) {
        PyErr_SetString(sumo_error ? sumo_error : PyExc_RuntimeError, e.what());
        return false;
    } catch (...) {
        PyErr_SetString(sumo_error ? sumo_error : PyExc_RuntimeError, "unknown SUMO error");
        return false;
    }
    return true;
}

// libsumo::Vehicle::<name>(std::string const&), in the Itanium C++ ABI with libstdc++'s
// std::__cxx11::basic_string (the ABI of g++ >= 5 and of the manylinux_2_28 wheels).
std::string mangled(const std::string& name) {
    return "_ZN7libsumo7Vehicle" + std::to_string(name.size()) + name +
           "ERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEE";
}

// bind(path, error_class, fatal_class, names) -> None: resolve libsumo::Vehicle::<name>
// for each of names (in order: read(k, ...) uses the k-th) and libsumo::Simulation::step
// in the loaded module at path.
PyObject* bind(PyObject*, PyObject* args) {
    const char* path;
    PyObject* error_class;
    PyObject* fatal_class;
    PyObject* names;
    if (!PyArg_ParseTuple(args, "sOOO", &path, &error_class, &fatal_class, &names))
        return nullptr;
    PyObject* seq = PySequence_Fast(names, "names must be a sequence of str");
    if (!seq) return nullptr;
    void* handle = dlopen(path, RTLD_NOW | RTLD_NOLOAD);
    if (!handle) {
        Py_DECREF(seq);
        const char* why = dlerror();
        PyErr_Format(PyExc_OSError, "%s is not loaded: %s", path, why ? why : "?");
        return nullptr;
    }
    std::vector<DoubleGetter> found;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
    for (Py_ssize_t i = 0; i < n; ++i) {
        const char* name = PyUnicode_AsUTF8(PySequence_Fast_GET_ITEM(seq, i));
        if (!name) {
            Py_DECREF(seq);
            dlclose(handle);
            return nullptr;
        }
        void* fn = dlsym(handle, mangled(name).c_str());
        if (!fn) {
            PyErr_Format(PyExc_OSError, "libsumo::Vehicle::%s(std::string const&) not found "
                         "in %s", name, path);
            Py_DECREF(seq);
            dlclose(handle);
            return nullptr;
        }
        found.push_back(reinterpret_cast<DoubleGetter>(fn));
    }
    Py_DECREF(seq);
    void* step = dlsym(handle, "_ZN7libsumo10Simulation4stepEd");
    void* lane = dlsym(handle, mangled("getLaneID").c_str());
    void* pos = dlsym(handle, mangled("getLanePosition").c_str());
    dlclose(handle);  // drops our reference only: Python's import keeps the module loaded
    if (!step || !lane || !pos) {
        PyErr_Format(PyExc_OSError, "libsumo::Simulation::step(double) or "
                     "libsumo::Vehicle::getLaneID/getLanePosition not found in %s", path);
        return nullptr;
    }
    lane_of = reinterpret_cast<StringGetter>(lane);
    lane_pos = reinterpret_cast<DoubleGetter>(pos);
    getters.swap(found);
    sumo_step = reinterpret_cast<Step>(step);
    Py_XDECREF(sumo_error);
    Py_XDECREF(sumo_fatal);
    Py_INCREF(error_class);
    Py_INCREF(fatal_class);
    sumo_error = error_class;
    sumo_fatal = fatal_class;
    Py_RETURN_NONE;
}

// read(k, ids, out) -> None: out[i] = the k-th bound getter of ids[i], for every i.
PyObject* read(PyObject*, PyObject* args) {
    Py_ssize_t k;
    PyObject* ids;
    PyObject* out_obj;
    if (!PyArg_ParseTuple(args, "nOO", &k, &ids, &out_obj)) return nullptr;
    if (!check_ids(ids)) return nullptr;
    if (k < 0 || k >= static_cast<Py_ssize_t>(getters.size())) {
        PyErr_SetString(PyExc_IndexError, "no such getter bound");
        return nullptr;
    }
    Py_buffer out;
    if (!typed_buffer<double>(out_obj, &out, "d", PySequence_Fast_GET_SIZE(ids), "out"))
        return nullptr;
    DoubleGetter get = getters[k];
    double* values = static_cast<double*>(out.buf);
    bool ok = for_each_id(ids, [&](Py_ssize_t i, const std::string& id) { values[i] = get(id); });
    PyBuffer_Release(&out);
    if (!ok) return nullptr;
    Py_RETURN_NONE;
}

// bind_lanes(lane_ids) -> None: the lane codes of read_lanes (code = index in lane_ids;
// empty names bind nothing).
PyObject* bind_lanes(PyObject*, PyObject* args) {
    PyObject* ids;
    if (!PyArg_ParseTuple(args, "O", &ids)) return nullptr;
    PyObject* seq = PySequence_Fast(ids, "lane_ids must be a sequence of str");
    if (!seq) return nullptr;
    std::unordered_map<std::string, long long> codes;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
    codes.reserve(static_cast<size_t>(n));
    for (Py_ssize_t i = 0; i < n; ++i) {
        Py_ssize_t len;
        const char* c = PyUnicode_AsUTF8AndSize(PySequence_Fast_GET_ITEM(seq, i), &len);
        if (!c) {
            Py_DECREF(seq);
            return nullptr;
        }
        if (len > 0)  // "" (no lane: a vehicle off the road) has no code
            codes.emplace(std::string(c, static_cast<size_t>(len)), static_cast<long long>(i));
    }
    Py_DECREF(seq);
    lane_codes.swap(codes);
    Py_RETURN_NONE;
}

// read_lanes(ids, codes, pos) -> None: codes[i] = the code of ids[i]'s lane (-1: a lane
// bind_lanes was not given), pos[i] = its lane position.
PyObject* read_lanes(PyObject*, PyObject* args) {
    PyObject* ids;
    PyObject* codes_obj;
    PyObject* pos_obj;
    if (!PyArg_ParseTuple(args, "OOO", &ids, &codes_obj, &pos_obj)) return nullptr;
    if (!lane_of || !lane_pos) {
        PyErr_SetString(PyExc_RuntimeError, "not bound");
        return nullptr;
    }
    if (!check_ids(ids)) return nullptr;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(ids);
    Py_buffer codes_out, pos_out;
    if (!typed_buffer<long long>(codes_obj, &codes_out, "qlL", n, "codes")) return nullptr;
    if (!typed_buffer<double>(pos_obj, &pos_out, "d", n, "pos")) {
        PyBuffer_Release(&codes_out);
        return nullptr;
    }
    long long* codes = static_cast<long long*>(codes_out.buf);
    double* pos = static_cast<double*>(pos_out.buf);
    bool ok = for_each_id(ids, [&](Py_ssize_t i, const std::string& id) {
        auto found = lane_codes.find(lane_of(id));
        codes[i] = found == lane_codes.end() ? -1 : found->second;
        pos[i] = lane_pos(id);
    });
    PyBuffer_Release(&codes_out);
    PyBuffer_Release(&pos_out);
    if (!ok) return nullptr;
    Py_RETURN_NONE;
}

// step(time) -> None: libsumo::Simulation::step(time) without the GIL.
PyObject* step(PyObject*, PyObject* args) {
    double time = 0.0;
    if (!PyArg_ParseTuple(args, "|d", &time)) return nullptr;
    if (!sumo_step || !sumo_error || !sumo_fatal) {
        PyErr_SetString(PyExc_RuntimeError, "not bound");
        return nullptr;
    }
    std::string error;
    bool failed = false;
    bool fatal = false;
    Py_BEGIN_ALLOW_THREADS
    try {
        sumo_step(time);
    } catch (const std::exception& e) {
        error = e.what();
        failed = true;
        const std::type_info* type = abi::__cxa_current_exception_type();
        fatal = type && std::string(type->name()) == "N7libsumo15FatalTraCIErrorE";
    } catch (...) {
        error = "unknown SUMO error";
        failed = true;
    }
    Py_END_ALLOW_THREADS
    if (failed) {
        PyErr_SetString(fatal ? sumo_fatal : sumo_error, error.c_str());
        return nullptr;
    }
    Py_RETURN_NONE;
}

PyMethodDef methods[] = {
    {"bind", bind, METH_VARARGS,
     "bind(path, error_class, fatal_class, names): find libsumo's functions in the loaded "
     "module"},
    {"read", read, METH_VARARGS,
     "read(k, ids, out): out[i] = the k-th bound getter of ids[i]"},
    {"bind_lanes", bind_lanes, METH_VARARGS,
     "bind_lanes(lane_ids): the lane codes of read_lanes (code = index in lane_ids)"},
    {"read_lanes", read_lanes, METH_VARARGS,
     "read_lanes(ids, codes, pos): each vehicle's lane code (-1: unknown) and position"},
    {"step", step, METH_VARARGS,
     "step(time=0.0): libsumo::Simulation::step(time) with the GIL released"},
    {nullptr, nullptr, 0, nullptr}};

PyModuleDef module = {PyModuleDef_HEAD_INIT, "_sumo_direct",
                      "libsumo's C++ functions called directly (roadload.sim.adapter).", -1,
                      methods, nullptr, nullptr, nullptr, nullptr};

}  // namespace

PyMODINIT_FUNC PyInit__sumo_direct(void) { return PyModule_Create(&module); }
