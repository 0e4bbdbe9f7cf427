// roadload.sim._sumo_direct: libsumo's public C++ functions called directly: one value of
// many vehicles per call, and SUMO's step with Python's GIL released.
//
// libsumo's Python getters (SWIG) read one value of one vehicle per call: the call itself
// (arguments parsed, the id converted to a std::string, a Python float built) costs about
// as much as SUMO's own lookup of the vehicle. This module calls the same C++ functions,
// libsumo::Vehicle::getSpeed(const std::string&) and its siblings (libsumo's public C++
// API, include/libsumo/Vehicle.h and Simulation.h in the eclipse-sumo wheel), for a whole
// list of ids in one Python call, writing the values into a float64 buffer. Nothing else
// of SUMO is called: no internal symbol, no object layout.
//
// It is not linked against SUMO. bind() finds the functions in the libsumo extension
// module that Python has already loaded (dlopen with RTLD_NOLOAD of its file, so the
// very same simulation), by their C++ names (the Itanium ABI's names of libsumo's public
// functions with libstdc++'s std::__cxx11::basic_string); a libsumo built without them
// (another C++ ABI, hidden symbols) makes bind() raise OSError and the adapter keeps
// SWIG's getters. SUMO's errors (an unknown vehicle) are raised as the exception class
// given to bind() (libsumo.TraCIException), with SUMO's message, as SWIG's getters raise
// them.
//
// read_lanes(ids, codes, pos[, rows]) reads each vehicle's lane id
// (libsumo::Vehicle::getLaneID) and lane position, and writes the lane's code among the
// ids given to bind_lanes (the listener's lane index) instead of the id: no Python string
// per vehicle. read_lane_indices(ids, out, rows) reads the lane index on the vehicle's
// edge alone (libsumo::Vehicle::getLaneIndex: no string at all). depart_info(...) returns the departed vehicles' vType ids and route keys
// and can write their lanes, positions and speeds at the rows asked for. events() returns
// the step's four id lists and SUMO's time in one call.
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
double (*sumo_time)() = nullptr;  // libsumo::Simulation::getTime()
StringGetter lane_of = nullptr;  // libsumo::Vehicle::getLaneID
StringGetter type_of = nullptr;  // libsumo::Vehicle::getTypeID
StringGetter route_id_of = nullptr;  // libsumo::Vehicle::getRouteID
std::vector<std::string> (*route_of)(const std::string&) = nullptr;  // ...::getRoute
// libsumo::Simulation::getDepartedIDList, getArrivedIDList, getStartingTeleportIDList,
// getEndingTeleportIDList
std::vector<std::string> (*event_lists[4])() = {nullptr, nullptr, nullptr, nullptr};
DoubleGetter lane_pos = nullptr;  // libsumo::Vehicle::getLanePosition
int (*lane_index_of)(const std::string&) = nullptr;  // libsumo::Vehicle::getLaneIndex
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

// A writable buffer of typed_buffer's, released when it goes out of scope.
struct Buffer {
    Py_buffer view;
    bool held = false;
    template <typename T>
    bool get(PyObject* obj, const char* formats, Py_ssize_t n, const char* what) {
        held = typed_buffer<T>(obj, &view, formats, n, what);
        return held;
    }
    template <typename T>
    T* data() { return static_cast<T*>(view.buf); }
    ~Buffer() {
        if (held) PyBuffer_Release(&view);
    }
};

// ids is a list or tuple (else TypeError, and false).
bool check_ids(PyObject* ids) {
    if (PyList_Check(ids) || PyTuple_Check(ids)) return true;
    PyErr_SetString(PyExc_TypeError, "ids must be a list or tuple of str");
    return false;
}

// each(i, id) for i = 0 .. n - 1 with ids[i] (ids[rows[i]] with rows) as a std::string.
// False with a Python error set where an id is not a str or SUMO raised (SUMO's message,
// as the exception class given to bind()).
template <typename Each>
bool for_each_row(PyObject* ids, Py_ssize_t n, Each each, const long long* rows = nullptr) {
    PyObject** items = PySequence_Fast_ITEMS(ids);
    std::string id;
    try {
        for (Py_ssize_t i = 0; i < n; ++i) {
            Py_ssize_t len;
            const char* s = PyUnicode_AsUTF8AndSize(items[rows ? rows[i] : i], &len);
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

// each(i, id) for every id of the list or tuple ids as a std::string; false with a Python
// error set where an id is not a str or SUMO raised (SUMO's message, as the exception
// class given to bind()).
template <typename Each>
bool for_each_id(PyObject* ids, Each each) {
    return for_each_row(ids, PySequence_Fast_GET_SIZE(ids), each);
}

// libsumo::Vehicle::<name>(std::string const&), in the Itanium C++ ABI with libstdc++'s
// std::__cxx11::basic_string (the ABI of g++ >= 5 and of the manylinux_2_28 wheels).
std::string mangled(const std::string& name) {
    return "_ZN7libsumo7Vehicle" + std::to_string(name.size()) + name +
           "ERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEE";
}

// dlsym of each of names (n) in handle into sym; "" when all are found, else the first
// name that is not.
std::string find_symbols(void* handle, const char* const* names, int n, void** sym) {
    for (int i = 0; i < n; ++i) {
        sym[i] = dlsym(handle, names[i]);
        if (!sym[i]) return names[i];
    }
    return "";
}

// bind(path, error_class, fatal_class, names) -> None: resolve libsumo::Vehicle::<name>
// for each of names (in order: read(k, ...) uses the k-th) and the other public functions
// below in the loaded module at path (else OSError).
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
    const std::string vehicle_names[6] = {mangled("getLaneID"), mangled("getLanePosition"),
                                          mangled("getTypeID"), mangled("getRouteID"),
                                          mangled("getRoute"), mangled("getLaneIndex")};
    const char* fixed[] = {
        "_ZN7libsumo10Simulation4stepEd",
        vehicle_names[0].c_str(), vehicle_names[1].c_str(), vehicle_names[2].c_str(),
        vehicle_names[3].c_str(), vehicle_names[4].c_str(),
        "_ZN7libsumo10Simulation17getDepartedIDListB5cxx11Ev",
        "_ZN7libsumo10Simulation16getArrivedIDListB5cxx11Ev",
        "_ZN7libsumo10Simulation25getStartingTeleportIDListB5cxx11Ev",
        "_ZN7libsumo10Simulation23getEndingTeleportIDListB5cxx11Ev",
        "_ZN7libsumo10Simulation7getTimeEv",
        vehicle_names[5].c_str(),
    };
    const int n_fixed = sizeof(fixed) / sizeof(fixed[0]);
    void* sym[n_fixed];
    std::string missing = find_symbols(handle, fixed, n_fixed, sym);
    if (!missing.empty()) {
        dlclose(handle);
        PyErr_Format(PyExc_OSError, "%s not found in %s", missing.c_str(), path);
        return nullptr;
    }
    sumo_step = reinterpret_cast<Step>(sym[0]);
    lane_of = reinterpret_cast<StringGetter>(sym[1]);
    lane_pos = reinterpret_cast<DoubleGetter>(sym[2]);
    type_of = reinterpret_cast<StringGetter>(sym[3]);
    route_id_of = reinterpret_cast<StringGetter>(sym[4]);
    route_of = reinterpret_cast<std::vector<std::string> (*)(const std::string&)>(sym[5]);
    for (int k = 0; k < 4; ++k)
        event_lists[k] = reinterpret_cast<std::vector<std::string> (*)()>(sym[6 + k]);
    sumo_time = reinterpret_cast<double (*)()>(sym[10]);
    lane_index_of = reinterpret_cast<int (*)(const std::string&)>(sym[11]);
    getters.swap(found);
    Py_XDECREF(sumo_error);
    Py_XDECREF(sumo_fatal);
    Py_INCREF(error_class);
    Py_INCREF(fatal_class);
    sumo_error = error_class;
    sumo_fatal = fatal_class;
    dlclose(handle);  // drops our reference only: Python's import keeps the module loaded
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
    Buffer out;
    if (!out.get<double>(out_obj, "d", PySequence_Fast_GET_SIZE(ids), "out")) return nullptr;
    DoubleGetter get = getters[k];
    double* values = out.data<double>();
    if (!for_each_id(ids, [&](Py_ssize_t i, const std::string& id) { values[i] = get(id); }))
        return nullptr;
    Py_RETURN_NONE;
}

// The lane code (-1: not among bind_lanes' lanes) and lane position of vehicle id through
// libsumo's getLaneID and getLanePosition.
void lane_by_id(const std::string& id, long long& code, double& pos) {
    auto found = lane_codes.find(lane_of(id));
    code = found == lane_codes.end() ? -1 : found->second;
    pos = lane_pos(id);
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

// read_lanes(ids, codes, pos[, rows]) -> None: codes[i] = the code of ids[i]'s lane (-1:
// a lane bind_lanes was not given), pos[i] = its lane position. With rows (an int64
// array), only the vehicles ids[rows[j]] are read, into codes[j] and pos[j] (no gather
// of the ids by the caller).
// The int64 array rows_obj into buf: rows (its data) and n (its length), each row an
// index of ids (of length all); false with a Python error set otherwise.
bool get_rows(PyObject* rows_obj, Py_ssize_t all, Buffer& buf, const long long*& rows,
              Py_ssize_t& n) {
    if (!buf.get<long long>(rows_obj, "qlL", 0, "rows")) return false;
    rows = buf.data<long long>();
    n = buf.view.len / static_cast<Py_ssize_t>(sizeof(long long));
    for (Py_ssize_t j = 0; j < n; ++j) {
        if (rows[j] < 0 || rows[j] >= all) {
            PyErr_Format(PyExc_IndexError, "rows[%zd] = %lld is not a row of ids", j, rows[j]);
            return false;
        }
    }
    return true;
}

PyObject* read_lanes(PyObject*, PyObject* args) {
    PyObject* ids;
    PyObject* codes_obj;
    PyObject* pos_obj;
    PyObject* rows_obj = nullptr;
    if (!PyArg_ParseTuple(args, "OOO|O", &ids, &codes_obj, &pos_obj, &rows_obj))
        return nullptr;
    if (!lane_of || !lane_pos) {
        PyErr_SetString(PyExc_RuntimeError, "not bound");
        return nullptr;
    }
    if (!check_ids(ids)) return nullptr;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(ids);
    Buffer codes_buf, pos_buf, rows_buf;
    const long long* rows = nullptr;
    if (rows_obj && !get_rows(rows_obj, n, rows_buf, rows, n)) return nullptr;
    if (!codes_buf.get<long long>(codes_obj, "qlL", n, "codes") ||
        !pos_buf.get<double>(pos_obj, "d", n, "pos"))
        return nullptr;
    long long* codes = codes_buf.data<long long>();
    double* pos = pos_buf.data<double>();
    if (!for_each_row(ids, n, [&](Py_ssize_t i, const std::string& id) {
            lane_by_id(id, codes[i], pos[i]);
        }, rows))
        return nullptr;
    Py_RETURN_NONE;
}

// read_lane_indices(ids, out, rows) -> None: out[j] = libsumo::Vehicle::getLaneIndex of
// ids[rows[j]] (an int: no lane id string).
PyObject* read_lane_indices(PyObject*, PyObject* args) {
    PyObject* ids;
    PyObject* out_obj;
    PyObject* rows_obj;
    if (!PyArg_ParseTuple(args, "OOO", &ids, &out_obj, &rows_obj)) return nullptr;
    if (!lane_index_of) {
        PyErr_SetString(PyExc_RuntimeError, "not bound");
        return nullptr;
    }
    if (!check_ids(ids)) return nullptr;
    Buffer out_buf, rows_buf;
    const long long* rows = nullptr;
    Py_ssize_t n = 0;
    if (!get_rows(rows_obj, PySequence_Fast_GET_SIZE(ids), rows_buf, rows, n)) return nullptr;
    if (!out_buf.get<long long>(out_obj, "qlL", n, "out")) return nullptr;
    long long* out = out_buf.data<long long>();
    if (!for_each_row(ids, n, [&](Py_ssize_t i, const std::string& id) {
            out[i] = static_cast<long long>(lane_index_of(id));
        }, rows))
        return nullptr;
    Py_RETURN_NONE;
}

// A new Python str of SUMO's (UTF-8) string.
PyObject* py_str(const std::string& value) {
    return PyUnicode_DecodeUTF8(value.data(), static_cast<Py_ssize_t>(value.size()),
                                "surrogateescape");
}

// The report's route key of vehicle id: libsumo's getRouteID, but for a route of the
// vehicle's own (SUMO's "!" + id: a trip's, or a route given inside the vehicle; or none)
// the first and last edge of getRoute as "first->last" ("" for an empty route).
std::string route_key(const std::string& id) {
    std::string route = route_id_of(id);
    if (!route.empty() && route[0] != '!') return route;
    const std::vector<std::string> edges = route_of(id);
    return edges.empty() ? std::string("->") : edges.front() + "->" + edges.back();
}

// depart_info(ids) -> (type ids, route keys): lists of str, of libsumo's getTypeID and of
// route_key(), without a Python string for every edge of every route.
//
// depart_info(ids, codes, pos, speeds[, row]) -> the same, and each vehicle's lane code
// and lane position (read_lanes) and speed written at rows row, row + 1, ... (0 by
// default) of the buffers (the departures' reads in one call).
PyObject* depart_info(PyObject*, PyObject* args) {
    PyObject* ids;
    PyObject* codes_obj = nullptr;
    PyObject* pos_obj = nullptr;
    PyObject* speeds_obj = nullptr;
    Py_ssize_t row = 0;
    if (!PyArg_ParseTuple(args, "O|OOOn", &ids, &codes_obj, &pos_obj, &speeds_obj, &row))
        return nullptr;
    if (!type_of || !route_id_of || !route_of || getters.empty()) {
        PyErr_SetString(PyExc_RuntimeError, "not bound");
        return nullptr;
    }
    if (!check_ids(ids)) return nullptr;
    if (row < 0) {
        PyErr_SetString(PyExc_ValueError, "row must be >= 0");
        return nullptr;
    }
    Py_ssize_t n = PySequence_Fast_GET_SIZE(ids);
    // the places: all three buffers, or none
    Buffer codes_buf, pos_buf, speeds_buf;
    const bool places = codes_obj != nullptr;
    if (places) {
        if (!speeds_obj) {
            PyErr_SetString(PyExc_TypeError, "codes, pos and speeds go together");
            return nullptr;
        }
        if (!codes_buf.get<long long>(codes_obj, "qlL", row + n, "codes") ||
            !pos_buf.get<double>(pos_obj, "d", row + n, "pos") ||
            !speeds_buf.get<double>(speeds_obj, "d", row + n, "speeds"))
            return nullptr;
    }
    long long* codes = places ? codes_buf.data<long long>() + row : nullptr;
    double* pos = places ? pos_buf.data<double>() + row : nullptr;
    double* speeds = places ? speeds_buf.data<double>() + row : nullptr;
    PyObject* lists[2] = {PyList_New(n), PyList_New(n)};
    bool ok = lists[0] && lists[1];
    auto put = [&](int k, Py_ssize_t i, const std::string& value) {
        PyObject* str = py_str(value);
        if (!str) return false;
        PyList_SET_ITEM(lists[k], i, str);
        return true;
    };
    bool put_ok = true;
    if (ok) {
        ok = for_each_id(ids, [&](Py_ssize_t i, const std::string& id) {
            if (!put_ok) return;
            put_ok = put(0, i, type_of(id)) && put(1, i, route_key(id));
            if (!places) return;
            speeds[i] = getters[0](id);
            lane_by_id(id, codes[i], pos[i]);
        });
    }
    if (!ok || !put_ok) {
        for (PyObject* list : lists) Py_XDECREF(list);
        if (!PyErr_Occurred()) PyErr_NoMemory();
        return nullptr;
    }
    return Py_BuildValue("(NN)", lists[0], lists[1]);
}

// A new Python list of the strings (NULL with a Python error).
PyObject* str_list(const std::vector<std::string>& values) {
    PyObject* list = PyList_New(static_cast<Py_ssize_t>(values.size()));
    if (!list) return nullptr;
    for (size_t i = 0; i < values.size(); ++i) {
        PyObject* str = py_str(values[i]);
        if (!str) {
            Py_DECREF(list);
            return nullptr;
        }
        PyList_SET_ITEM(list, static_cast<Py_ssize_t>(i), str);
    }
    return list;
}

// events() -> (departed, arrived, starting teleport, ending teleport, time): libsumo's id
// lists of the last step, as lists of str, and libsumo::Simulation::getTime(), in one call.
PyObject* events(PyObject*, PyObject*) {
    if (!event_lists[0]) {
        PyErr_SetString(PyExc_RuntimeError, "not bound");
        return nullptr;
    }
    PyObject* lists[4] = {nullptr, nullptr, nullptr, nullptr};
    double now = 0.0;
    bool failed = false;
    try {
        for (int k = 0; k < 4; ++k) {
            lists[k] = str_list(event_lists[k]());
            if (!lists[k]) break;
        }
        now = sumo_time();
    } catch (const std::exception& e) {
        PyErr_SetString(sumo_error ? sumo_error : PyExc_RuntimeError, e.what());
        failed = true;
    }
    if (failed || !lists[0] || !lists[1] || !lists[2] || !lists[3]) {
        for (PyObject* list : lists) Py_XDECREF(list);
        return nullptr;
    }
    return Py_BuildValue("(NNNNd)", lists[0], lists[1], lists[2], lists[3], now);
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
     "bind(path, error_class, fatal_class, names) -> None: find libsumo's public functions "
     "in the loaded module"},
    {"read", read, METH_VARARGS,
     "read(k, ids, out): out[i] = the k-th bound getter of ids[i]"},
    {"bind_lanes", bind_lanes, METH_VARARGS,
     "bind_lanes(lane_ids): the lane codes of read_lanes (code = index in lane_ids)"},
    {"read_lane_indices", read_lane_indices, METH_VARARGS,
     "read_lane_indices(ids, out, rows): each vehicle's lane index on its edge (of ids[rows])"},
    {"read_lanes", read_lanes, METH_VARARGS,
     "read_lanes(ids, codes, pos[, rows]): each vehicle's lane code (-1: unknown) and "
     "position (of ids[rows] with rows)"},
    {"depart_info", depart_info, METH_VARARGS,
     "depart_info(ids[, codes, pos, speeds[, row]]) -> (type ids, route keys)"},
    {"events", events, METH_NOARGS,
     "events() -> (departed, arrived, starting teleport, ending teleport) id lists, and "
     "SUMO's time"},
    {"step", step, METH_VARARGS,
     "step(time=0.0): libsumo::Simulation::step(time) with the GIL released"},
    {nullptr, nullptr, 0, nullptr}};

PyModuleDef module = {PyModuleDef_HEAD_INIT, "_sumo_direct",
                      "libsumo's public C++ functions called directly (roadload.sim.adapter).",
                      -1, methods, nullptr, nullptr, nullptr, nullptr};

}  // namespace

PyMODINIT_FUNC PyInit__sumo_direct(void) { return PyModule_Create(&module); }
