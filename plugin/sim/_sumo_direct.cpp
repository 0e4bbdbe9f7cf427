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
#include <typeinfo>
#include <string>
#include <vector>

namespace {

typedef double (*DoubleGetter)(const std::string&);
typedef void (*Step)(double);

std::vector<DoubleGetter> getters;
Step sumo_step = nullptr;  // libsumo::Simulation::step(double)
PyObject* sumo_error = nullptr;  // the exception class for SUMO's errors
PyObject* sumo_fatal = nullptr;  // ... and for libsumo::FatalTraCIError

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
    dlclose(handle);  // drops our reference only: Python's import keeps the module loaded
    if (!step) {
        PyErr_Format(PyExc_OSError, "libsumo::Simulation::step(double) not found in %s", path);
        return nullptr;
    }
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
    Py_buffer out;
    if (!PyArg_ParseTuple(args, "nOw*", &k, &ids, &out)) return nullptr;
    if (!PyList_Check(ids) && !PyTuple_Check(ids)) {
        PyBuffer_Release(&out);
        PyErr_SetString(PyExc_TypeError, "ids must be a list or tuple of str");
        return nullptr;
    }
    if (k < 0 || k >= static_cast<Py_ssize_t>(getters.size())) {
        PyBuffer_Release(&out);
        PyErr_SetString(PyExc_IndexError, "no such getter bound");
        return nullptr;
    }
    PyObject* seq = PySequence_Fast(ids, "ids must be a list or tuple of str");
    if (!seq) {
        PyBuffer_Release(&out);
        return nullptr;
    }
    Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
    if (out.itemsize != sizeof(double) || out.len < n * static_cast<Py_ssize_t>(sizeof(double))) {
        Py_DECREF(seq);
        PyBuffer_Release(&out);
        PyErr_SetString(PyExc_ValueError, "out must be a float64 buffer of len(ids) values");
        return nullptr;
    }
    DoubleGetter get = getters[k];
    double* values = static_cast<double*>(out.buf);
    PyObject** items = PySequence_Fast_ITEMS(seq);
    std::string id;
    PyObject* failed = nullptr;
    try {
        for (Py_ssize_t i = 0; i < n; ++i) {
            Py_ssize_t len;
            const char* s = PyUnicode_AsUTF8AndSize(items[i], &len);
            if (!s) {
                failed = Py_None;
                break;
            }
            id.assign(s, static_cast<size_t>(len));
            values[i] = get(id);
        }
    } catch (const std::exception& e) {
        PyErr_SetString(sumo_error ? sumo_error : PyExc_RuntimeError, e.what());
        failed = Py_None;
    } catch (...) {
        PyErr_SetString(sumo_error ? sumo_error : PyExc_RuntimeError, "unknown SUMO error");
        failed = Py_None;
    }
    Py_DECREF(seq);
    PyBuffer_Release(&out);
    if (failed) return nullptr;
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
    {"step", step, METH_VARARGS,
     "step(time=0.0): libsumo::Simulation::step(time) with the GIL released"},
    {nullptr, nullptr, 0, nullptr}};

PyModuleDef module = {PyModuleDef_HEAD_INIT, "_sumo_direct",
                      "libsumo's C++ functions called directly (roadload.sim.adapter).", -1,
                      methods, nullptr, nullptr, nullptr, nullptr};

}  // namespace

PyMODINIT_FUNC PyInit__sumo_direct(void) { return PyModule_Create(&module); }
