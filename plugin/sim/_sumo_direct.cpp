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
// read_speeds(ids, handles, out, epoch, token) reads the speeds of the vehicles of a step
// without SUMO's lookup of each vehicle by id (a std::map search: about 260 ns a vehicle
// right after SUMO's step on the Berlin city, against about 20 ns for the speed itself).
// It keeps, in the caller's int64 array `handles` (one per row, 0 = unknown), the address
// of each vehicle's SUMO object, found once by libsumo::Helper::getVehicle(id) (the lookup
// of every libsumo getter), and then reads it as libsumo::Vehicle::getSpeed does:
// Vehicle::isVisible(veh) ? veh->getSpeed() : INVALID_DOUBLE_VALUE, with MSVehicle's own
// getSpeed (only for objects whose vtable is MSVehicle's; meso's vehicles keep the
// lookup). These are SUMO's internal, exported symbols, not libsumo's public API, so bind()
// checks what it relies on (the symbols, and that libsumo's own MSNet::VehicleStateListener
// has the vtable layout declared below) and reports whether the object reads are
// available; without them the adapter reads through the public functions.
//
// A kept address is only used while the object is known to be alive. SUMO deletes a
// departed vehicle only after telling MSNet's vehicle state listeners (ARRIVED, in
// MSVehicleControl::removePending, also for libsumo's vehicle.remove, which deletes at
// once, between steps). The module registers such a listener: every vehicle object that
// any state change names (built, departed, teleported, arrived, rerouted, ...) is looked
// up by id again at the next read, which raises SUMO's error for a deleted vehicle as
// libsumo's getters do. All kept addresses are dropped (epoch), and the listener is
// registered again, when the simulation is another MSNet or SUMO's time moved by other
// than one step since the last read (a loaded state, which frees every vehicle without
// telling the listeners; a simulation loaded anew; or steps without a read); and the
// kept addresses are dropped when another reader (token) read in between, since the
// first read after a state change consumes it.
//
// read_lanes_at(ids, handles, codes, pos, epoch, token) reads the lane code and lane
// position of some of those rows (a gather of the handles; the listener's re-reads) the
// same way: libsumo's getLaneID and getLanePosition (MSVehicle's isOnRoad, getLane,
// getPositionOnLane, MSBaseVehicle's isParking) with the lane's object mapped to its code
// (the lanes of bind_lanes, found by MSLane::dictionary). It uses the state changes
// without consuming them, so it may come before or after read_speeds.
//
// read_advance(...) is read_speeds followed, for the same rows and while their vehicle
// objects are at hand, by the lane tracking of the listener's lane_reads="on-change"
// (positions advanced by v * dt, vehicles moved on to a lane's single successor, the
// lanes near their end and a rotating few positions read as read_lanes_at reads them,
// the reads checked and stored): the rules of roadload.physics.kernel.advance_positions,
// strays and check_rereads (docs/DEVELOPING.md: "After SUMO's step everything is cold").
// depart_info(...) returns the departed vehicles' vType ids and route keys and, through
// the objects, writes their handles, lanes, positions and speeds at the rows asked for.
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

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <exception>
#include <mutex>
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
StringGetter type_of = nullptr;  // libsumo::Vehicle::getTypeID
StringGetter route_id_of = nullptr;  // libsumo::Vehicle::getRouteID
std::vector<std::string> (*route_of)(const std::string&) = nullptr;  // ...::getRoute
// libsumo::Simulation::getDepartedIDList, getArrivedIDList, getStartingTeleportIDList,
// getEndingTeleportIDList
std::vector<std::string> (*event_lists[4])() = {nullptr, nullptr, nullptr, nullptr};
DoubleGetter lane_pos = nullptr;  // libsumo::Vehicle::getLanePosition
std::unordered_map<std::string, long long> lane_codes;  // lane id -> code (bind_lanes)
PyObject* sumo_error = nullptr;  // the exception class for SUMO's errors
PyObject* sumo_fatal = nullptr;  // ... and for libsumo::FatalTraCIError

// SUMO's vehicle objects (read_speeds); C++ member functions called with `this` first
struct VehicleObjects {
    void* (*vehicle_of)(const std::string&);  // libsumo::Helper::getVehicle -> MSBaseVehicle*
    bool (*visible)(const void*);  // libsumo::Vehicle::isVisible(SUMOVehicle const*)
    double (*speed_of)(const void*);  // MSVehicle::getSpeed() const
    const void* vptr;  // an MSVehicle's vtable pointer (&vtable for MSVehicle + 2 entries)
    void* (*net)();  // MSNet::getInstance()
    void (*add)(void*, void*);  // MSNet::addVehicleStateListener(VehicleStateListener*)
    void (*remove)(void*, void*);  // MSNet::removeVehicleStateListener(VehicleStateListener*)
    double (*time)();  // libsumo::Simulation::getTime()
    bool (*on_road)(const void*);  // MSVehicle::isOnRoad() const
    bool (*parking)(const void*);  // MSBaseVehicle::isParking() const
    const void* (*lane)(const void*);  // MSVehicle::getLane() const -> MSLane*
    double (*lane_pos)(const void*);  // MSVehicle::getPositionOnLane() const
    void* (*lane_named)(const std::string&);  // MSLane::dictionary(id) -> MSLane* or nullptr
    double (*step_length)();  // libsumo::Simulation::getDeltaT()
};
VehicleObjects objects{};
bool have_objects = false;
const double INVALID_DOUBLE_VALUE = -1073741824.0;  // libsumo::INVALID_DOUBLE_VALUE

// The vehicles whose state changed since the last read_speeds (their kept addresses are
// not used again). Filled during SUMO's step, which runs without the GIL.
std::mutex touched_mutex;
std::vector<const void*> touched;

// The layout of MSNet::VehicleStateListener (microsim/MSNet.h): a virtual destructor and
// vehicleStateChanged(const SUMOVehicle*, MSNet::VehicleState, const std::string&); bind()
// compares it with libsumo's own listener's vtable.
class TouchListener {
public:
    virtual ~TouchListener() {}
    virtual void vehicleStateChanged(const void* vehicle, int, const std::string&) {
        std::lock_guard<std::mutex> lock(touched_mutex);
        touched.push_back(vehicle);
    }
};
TouchListener* listener = nullptr;  // never deleted: an MSNet may still hold it
void* listened_net = nullptr;  // the MSNet it is registered with
long long epoch = 1;  // kept addresses are valid in this epoch only
long long nets = 0;  // new networks listened to: which the lane objects below belong to
// MSLane* -> lane code: an open-addressing table (linear probing, the entries of a probe
// in one cache line), read for a few dozen vehicles a step right after SUMO's step, where
// std::unordered_map's bucket and node are two cache misses and its prime modulus a
// division.
class LaneObjectCodes {
public:
    void build(const std::vector<std::pair<const void*, long long>>& pairs) {
        size_t size = 16;
        while (size < 2 * pairs.size()) size *= 2;
        entries_.assign(size, Entry{nullptr, -1});
        mask_ = size - 1;
        for (const auto& kv : pairs) {
            size_t h = slot(kv.first);
            while (entries_[h].key && entries_[h].key != kv.first) h = (h + 1) & mask_;
            entries_[h] = Entry{kv.first, kv.second};
        }
    }
    long long find(const void* key) const {
        if (entries_.empty() || !key) return -1;
        for (size_t h = slot(key);; h = (h + 1) & mask_) {
            if (entries_[h].key == key) return entries_[h].code;
            if (!entries_[h].key) return -1;
        }
    }

private:
    struct Entry {
        const void* key;
        long long code;
    };
    size_t slot(const void* key) const {  // Fibonacci hashing of the address
        return static_cast<size_t>((reinterpret_cast<uintptr_t>(key) >> 4) *
                                   0x9E3779B97F4A7C15ull >> 20) & mask_;
    }
    std::vector<Entry> entries_;
    size_t mask_ = 0;
};
LaneObjectCodes lane_object_codes;
long long lane_objects_net = -1;  // the value of nets they were found in
long long last_token = 0;  // the reader that read last
double last_time = -1e300;  // SUMO's time at the last read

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

// each(i, nullptr) for i = 0 .. n - 1; where it returns false (it needs the id), again as
// each(i, &id) with ids[i] as a std::string (ids[rows[i]] with rows), which must then
// return true. False with a Python error set where an id is not a str or SUMO raised
// (SUMO's message, as the exception class given to bind()).
template <typename Each>
bool for_each_handle(PyObject* ids, Py_ssize_t n, Each each,
                     const long long* rows = nullptr) {
    PyObject** items = PySequence_Fast_ITEMS(ids);
    std::string id;
    try {
        for (Py_ssize_t i = 0; i < n; ++i) {
            if (each(i, nullptr)) continue;
            Py_ssize_t len;
            const char* s = PyUnicode_AsUTF8AndSize(items[rows ? rows[i] : i], &len);
            if (!s) return false;
            id.assign(s, static_cast<size_t>(len));
            each(i, &id);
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
    return for_each_handle(ids, PySequence_Fast_GET_SIZE(ids),
                           [&](Py_ssize_t i, const std::string* id) -> bool {
                               if (!id) return false;
                               each(i, *id);
                               return true;
                           });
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

// Registers the listener with the simulation now running (once) and drops every kept
// address. Throws what MSNet::getInstance throws without a simulation.
// new_network: the lanes may be other objects too (another simulation; SUMO's time
// went back, as with libsumo.load), so the lane objects are found again at the next
// read_lanes_at (some 10 ms on the city's 9,000 lanes).
void listen(void* net, bool new_network) {
    objects.remove(net, listener);  // not there: nothing happens
    objects.add(net, listener);
    listened_net = net;
    if (new_network) ++nets;
    std::lock_guard<std::mutex> lock(touched_mutex);
    touched.clear();
    ++epoch;
}

// Finds SUMO's symbols of the vehicle objects in the loaded module (handle), checks the
// listener layout and listens to the simulation now running. "" when the object reads are
// available, else why not.
std::string bind_objects(void* handle) {
    have_objects = false;
    const char* names[] = {
        "_ZN7libsumo6Helper10getVehicleERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEE",
        "_ZN7libsumo7Vehicle9isVisibleEPK11SUMOVehicle",
        "_ZNK9MSVehicle8getSpeedEv",
        "_ZTV9MSVehicle",
        "_ZN5MSNet11getInstanceEv",
        "_ZN5MSNet23addVehicleStateListenerEPNS_20VehicleStateListenerE",
        "_ZN5MSNet26removeVehicleStateListenerEPNS_20VehicleStateListenerE",
        "_ZN7libsumo10Simulation7getTimeEv",
        "_ZTVN7libsumo6Helper20VehicleStateListenerE",
        "_ZN7libsumo6Helper20VehicleStateListenerD1Ev",
        "_ZN7libsumo6Helper20VehicleStateListenerD0Ev",
        "_ZN7libsumo6Helper20VehicleStateListener19vehicleStateChangedEPK11SUMOVehicleN5MSNet12"
        "VehicleStateERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEE",
        "_ZNK9MSVehicle8isOnRoadEv",
        "_ZNK13MSBaseVehicle9isParkingEv",
        "_ZNK9MSVehicle7getLaneEv",
        "_ZNK9MSVehicle17getPositionOnLaneEv",
        "_ZN6MSLane10dictionaryERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEE",
        "_ZN7libsumo10Simulation9getDeltaTEv",
    };
    const int n = sizeof(names) / sizeof(names[0]);
    void* sym[n];
    std::string missing = find_symbols(handle, names, n, sym);
    if (!missing.empty()) return "SUMO's " + missing + " not found";
    // libsumo's own listener: [offset, typeinfo, ~D1, ~D0, vehicleStateChanged]
    void* const* helper_vtable = static_cast<void* const*>(sym[8]);
    if (helper_vtable[2] != sym[9] || helper_vtable[3] != sym[10] || helper_vtable[4] != sym[11])
        return "MSNet::VehicleStateListener's vtable is not laid out as expected";
    objects.vehicle_of = reinterpret_cast<void* (*)(const std::string&)>(sym[0]);
    objects.visible = reinterpret_cast<bool (*)(const void*)>(sym[1]);
    objects.speed_of = reinterpret_cast<double (*)(const void*)>(sym[2]);
    objects.vptr = static_cast<void* const*>(sym[3]) + 2;
    objects.net = reinterpret_cast<void* (*)()>(sym[4]);
    objects.add = reinterpret_cast<void (*)(void*, void*)>(sym[5]);
    objects.remove = reinterpret_cast<void (*)(void*, void*)>(sym[6]);
    objects.time = reinterpret_cast<double (*)()>(sym[7]);
    objects.on_road = reinterpret_cast<bool (*)(const void*)>(sym[12]);
    objects.parking = reinterpret_cast<bool (*)(const void*)>(sym[13]);
    objects.lane = reinterpret_cast<const void* (*)(const void*)>(sym[14]);
    objects.lane_pos = reinterpret_cast<double (*)(const void*)>(sym[15]);
    objects.lane_named = reinterpret_cast<void* (*)(const std::string&)>(sym[16]);
    objects.step_length = reinterpret_cast<double (*)()>(sym[17]);
    if (!listener) listener = new TouchListener();
    try {
        listen(objects.net(), true);
    } catch (const std::exception& e) {
        return std::string("no simulation: ") + e.what();
    }
    last_token = 0;
    last_time = -1e300;
    have_objects = true;
    return "";
}

// bind(path, error_class, fatal_class, names) -> None or str: resolve libsumo::Vehicle::<name>
// for each of names (in order: read(k, ...) uses the k-th) and libsumo::Simulation::step
// in the loaded module at path (else OSError); and the vehicle objects of read_speeds,
// listening to the simulation now running: None when they are available, else a str
// saying why not (read_speeds then raises).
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
    const std::string vehicle_names[5] = {mangled("getLaneID"), mangled("getLanePosition"),
                                          mangled("getTypeID"), mangled("getRouteID"),
                                          mangled("getRoute")};
    const char* fixed[] = {
        "_ZN7libsumo10Simulation4stepEd",
        vehicle_names[0].c_str(), vehicle_names[1].c_str(), vehicle_names[2].c_str(),
        vehicle_names[3].c_str(), vehicle_names[4].c_str(),
        "_ZN7libsumo10Simulation17getDepartedIDListB5cxx11Ev",
        "_ZN7libsumo10Simulation16getArrivedIDListB5cxx11Ev",
        "_ZN7libsumo10Simulation25getStartingTeleportIDListB5cxx11Ev",
        "_ZN7libsumo10Simulation23getEndingTeleportIDListB5cxx11Ev",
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
    getters.swap(found);
    Py_XDECREF(sumo_error);
    Py_XDECREF(sumo_fatal);
    Py_INCREF(error_class);
    Py_INCREF(fatal_class);
    sumo_error = error_class;
    sumo_fatal = fatal_class;
    std::string why = bind_objects(handle);
    dlclose(handle);  // drops our reference only: Python's import keeps the module loaded
    if (why.empty()) Py_RETURN_NONE;
    return PyUnicode_FromString(why.c_str());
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

// Which kept handles a read may use (the notes at the top): none (all_stale), or those not
// named by a state change (gone, sorted). consume: the read covers all the caller's rows
// (read_speeds), which then no longer need the state changes. False with a Python error.
struct Validity {
    bool all_stale = false;
    std::vector<const void*> gone;
};
bool validity(long long their_epoch, long long token, bool consume, Validity& v) {
    try {
        // SUMO's time moved other than by one step (or not at all) since the last read:
        // a state loaded (simulation.loadState frees every vehicle without telling the
        // listeners), a simulation loaded anew (libsumo.load: maybe a new MSNet where the
        // old one was), or steps without a read. Then, as in another simulation, the
        // listener is registered again (once) and no handle is trusted.
        void* net = objects.net();
        double now = objects.time();
        double moved = now - last_time;
        last_time = now;
        if (net != listened_net || moved < 0.0)
            listen(net, true);
        else if (moved != 0.0 && std::abs(moved - objects.step_length()) > 1e-9)
            listen(net, false);
        if (token != last_token) ++epoch;  // another reader consumed the state changes
        last_token = token;
        std::lock_guard<std::mutex> lock(touched_mutex);
        if (consume)
            v.gone.swap(touched);
        else
            v.gone = touched;
    } catch (const std::exception& e) {
        PyErr_SetString(sumo_error ? sumo_error : PyExc_RuntimeError, e.what());
        return false;
    }
    std::sort(v.gone.begin(), v.gone.end());
    v.all_stale = their_epoch != epoch;
    return true;
}

// libsumo::Vehicle::getSpeed of an MSVehicle object.
double object_speed(const void* veh) {
    return objects.visible(veh) ? objects.speed_of(veh) : INVALID_DOUBLE_VALUE;
}

long long lane_object_code(const void* lane);

// libsumo::Vehicle::getLaneID (as its code) and getLanePosition of an MSVehicle object.
void object_lane(const void* veh, long long& code, double& pos) {
    const bool on_road = objects.on_road(veh);
    code = on_road ? lane_object_code(objects.lane(veh)) : -1;
    pos = on_road || objects.parking(veh) ? objects.lane_pos(veh) : INVALID_DOUBLE_VALUE;
}

// The MSVehicle object of vehicle id (SUMO's error for an unknown id), or nullptr for a
// vehicle of another class (meso's).
const void* object_of(const std::string& id) {
    const void* veh = objects.vehicle_of(id);
    return *static_cast<const void* const*>(veh) == objects.vptr ? veh : nullptr;
}

// For each row i: fast(i, veh) with the vehicle's MSVehicle object, kept in handles[i]
// where that is valid, else looked up by ids[i] and kept; by_id(i, id) for a vehicle that
// is not an MSVehicle (handle 0). Errors as for_each_handle.
template <typename Fast, typename ById>
bool for_each_vehicle(PyObject* ids, Py_ssize_t n, long long* handles, const Validity& v,
                      Fast fast, ById by_id, const long long* rows = nullptr) {
    return for_each_handle(ids, n, [&](Py_ssize_t i, const std::string* id) -> bool {
        long long& handle = handles[rows ? rows[i] : i];
        const void* veh = v.all_stale ? nullptr : reinterpret_cast<const void*>(handle);
        if (veh && !v.gone.empty() && std::binary_search(v.gone.begin(), v.gone.end(), veh))
            veh = nullptr;
        if (!veh) {
            if (!id) return false;  // ask for the id
            veh = object_of(*id);
            handle = reinterpret_cast<long long>(veh);
            if (!veh) {  // not an MSVehicle
                by_id(i, *id);
                return true;
            }
        }
        fast(i, veh);
        return true;
    }, rows);
}

// The arguments common to the object reads: ids, the handles buffer, the epoch and token.
// row: the ids' rows start there in the caller's buffers (depart_info), which need as
// many more entries.
bool object_read_start(PyObject* ids, PyObject* handles_obj, Buffer& handles,
                       Py_ssize_t row = 0) {
    if (!have_objects || getters.empty()) {
        PyErr_SetString(PyExc_RuntimeError, "the vehicle objects are not bound");
        return false;
    }
    if (!check_ids(ids)) return false;
    return handles.get<long long>(handles_obj, "qlL", row + PySequence_Fast_GET_SIZE(ids),
                                  "handles");
}

// out[i] = the speed of ids[i] through the vehicle objects (for_each_vehicle), the state
// changes v consumed. False with a Python error where SUMO raised; the rows after it
// then still need the changes, which are given back.
bool speeds_of(PyObject* ids, Py_ssize_t n, long long* handles, Validity& v, double* out) {
    if (for_each_vehicle(
            ids, n, handles, v,
            [&](Py_ssize_t i, const void* veh) { out[i] = object_speed(veh); },
            [&](Py_ssize_t i, const std::string& id) { out[i] = getters[0](id); }))
        return true;
    std::lock_guard<std::mutex> lock(touched_mutex);
    touched.insert(touched.end(), v.gone.begin(), v.gone.end());
    return false;
}

// read_speeds(ids, handles, out, epoch, token) -> epoch: out[i] = the speed of ids[i]
// (libsumo::Vehicle::getSpeed), through the vehicle object kept in handles[i] where it is
// valid (see the notes at the top), else looked up by ids[i] and kept. handles are all
// the caller's rows; epoch is what the caller's previous call returned (0 at first),
// token the caller's own number (not 0). SUMO's error for an unknown vehicle as read()
// raises it; the handles read until then are kept.
PyObject* read_speeds(PyObject*, PyObject* args) {
    PyObject* ids;
    PyObject* handles_obj;
    PyObject* out_obj;
    long long their_epoch, token;
    if (!PyArg_ParseTuple(args, "OOOLL", &ids, &handles_obj, &out_obj, &their_epoch, &token))
        return nullptr;
    Buffer handles, out_buf;
    if (!object_read_start(ids, handles_obj, handles)) return nullptr;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(ids);
    if (!out_buf.get<double>(out_obj, "d", n, "out")) return nullptr;
    Validity v;
    if (!validity(their_epoch, token, true, v) ||
        !speeds_of(ids, n, handles.data<long long>(), v, out_buf.data<double>()))
        return nullptr;
    return PyLong_FromLongLong(epoch);
}

// The lane code (-1: not among bind_lanes' lanes) and lane position of vehicle id through
// libsumo's getLaneID and getLanePosition.
void lane_by_id(const std::string& id, long long& code, double& pos) {
    auto found = lane_codes.find(lane_of(id));
    code = found == lane_codes.end() ? -1 : found->second;
    pos = lane_pos(id);
}

// The lane code of an MSLane object (-1: not among bind_lanes' lanes), the lanes found in
// the simulation now running.
long long lane_object_code(const void* lane) {
    if (lane_objects_net != nets) {
        std::vector<std::pair<const void*, long long>> codes;
        codes.reserve(lane_codes.size());
        for (const auto& named : lane_codes) {
            const void* obj = objects.lane_named(named.first);
            if (obj) codes.emplace_back(obj, named.second);
        }
        lane_object_codes.build(codes);
        lane_objects_net = nets;
    }
    return lane_object_codes.find(lane);
}

// read_lanes_at(ids, handles, codes, pos, epoch, token[, rows]) -> None: read_lanes() of
// some of the caller's rows (handles: theirs, gathered; the handles looked up are written
// there), through their kept vehicle objects. With rows (int64), ids and handles are all
// the caller's rows and only the rows named are read: codes[j] and pos[j] are those of
// ids[rows[j]] (no gather of ids and handles by the caller). The state changes are not
// consumed.
PyObject* read_lanes_at(PyObject*, PyObject* args) {
    PyObject* ids;
    PyObject* handles_obj;
    PyObject* codes_obj;
    PyObject* pos_obj;
    PyObject* rows_obj = nullptr;
    long long their_epoch, token;
    if (!PyArg_ParseTuple(args, "OOOOLL|O", &ids, &handles_obj, &codes_obj, &pos_obj,
                          &their_epoch, &token, &rows_obj))
        return nullptr;
    Buffer handles, codes_buf, pos_buf, rows_buf;
    if (!object_read_start(ids, handles_obj, handles)) return nullptr;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(ids);
    const long long* rows = nullptr;
    if (rows_obj) {
        if (!rows_buf.get<long long>(rows_obj, "qlL", 0, "rows")) return nullptr;
        rows = rows_buf.data<long long>();
        const Py_ssize_t all = n;
        n = rows_buf.view.len / static_cast<Py_ssize_t>(sizeof(long long));
        for (Py_ssize_t j = 0; j < n; ++j) {
            if (rows[j] < 0 || rows[j] >= all) {
                PyErr_Format(PyExc_IndexError, "rows[%zd] = %lld is not a row of ids", j,
                             rows[j]);
                return nullptr;
            }
        }
    }
    if (!codes_buf.get<long long>(codes_obj, "qlL", n, "codes") ||
        !pos_buf.get<double>(pos_obj, "d", n, "pos"))
        return nullptr;
    long long* codes = codes_buf.data<long long>();
    double* pos = pos_buf.data<double>();
    Validity v;
    if (!validity(their_epoch, token, false, v) ||
        !for_each_vehicle(
            ids, n, handles.data<long long>(), v,
            [&](Py_ssize_t i, const void* veh) { object_lane(veh, codes[i], pos[i]); },
            [&](Py_ssize_t i, const std::string& id) { lane_by_id(id, codes[i], pos[i]); },
            rows))
        return nullptr;
    Py_RETURN_NONE;
}

// read_advance(ids, handles, speeds, pos, codes, ends, epoch, token, dt, first, every,
//              margin, tol, successor, length, end_by_code, code_edge)
//     -> (epoch, moved, checks, rereads, ok)
// read_speeds() into speeds, and the lane tracking of the listener's lane_reads="on-change"
// for the same rows while their vehicle objects are at hand: the rules of
// roadload.physics.kernel.advance_positions, strays and check_rereads in one pass, with the
// lanes and positions that they need read as read_lanes_at reads them. Per row i (pos,
// codes, ends: the caller's lane position [m], lane code and the position from which the
// lane is read again [m]):
//   - pos[i] += speeds[i] * dt (SUMO's Euler update, bit for bit: no contraction);
//   - a vehicle at or past ends[i] whose lane c has a single successor (successor[c] >= 0)
//     and whose position passed the lane's length[c], short of the successor's
//     end_by_code, is moved on to it at pos - length[c] (counted in moved); any other at
//     or past ends[i] has its lane and position read again;
//   - of the others, every every-th row from first has its position read (counted in
//     checks), and its lane read again too where the position is off the advanced one by
//     more than tol;
//   - the lanes and positions read again (rereads) are stored in codes, pos and ends
//     (ends = end_by_code of the lane; the last entry for an unknown lane) if each is
//     what SUMO's update allows: on the same edge (code_edge) the advanced position
//     itself (within tol), on another the advanced position less at least the old edge's
//     shortest lane (end_by_code + margin); else nothing is stored and ok is False.
// successor and length are per lane code, end_by_code and code_edge per lane code with
// a last entry for code -1. The speeds are read first (SUMO's error as read_speeds raises
// it, before any position moved); epoch as read_speeds returns it.
PyObject* read_advance(PyObject*, PyObject* args) {
    PyObject *ids, *handles_obj, *speeds_obj, *pos_obj, *codes_obj, *ends_obj;
    PyObject *successor_obj, *length_obj, *end_by_code_obj, *code_edge_obj;
    long long their_epoch, token;
    double dt, margin, tol;
    Py_ssize_t first, every;
    if (!PyArg_ParseTuple(args, "OOOOOOLLdnnddOOOO", &ids, &handles_obj, &speeds_obj,
                          &pos_obj, &codes_obj, &ends_obj, &their_epoch, &token, &dt, &first,
                          &every, &margin, &tol, &successor_obj, &length_obj,
                          &end_by_code_obj, &code_edge_obj))
        return nullptr;
    if (every < 1) {
        PyErr_SetString(PyExc_ValueError, "every must be >= 1");
        return nullptr;
    }
    Buffer handles_buf, speeds_buf, pos_buf, codes_buf, ends_buf;
    Buffer successor_buf, length_buf, end_by_code_buf, code_edge_buf;
    if (!object_read_start(ids, handles_obj, handles_buf)) return nullptr;
    const Py_ssize_t n = PySequence_Fast_GET_SIZE(ids);
    if (!speeds_buf.get<double>(speeds_obj, "d", n, "speeds") ||
        !pos_buf.get<double>(pos_obj, "d", n, "pos") ||
        !codes_buf.get<long long>(codes_obj, "qlL", n, "codes") ||
        !ends_buf.get<double>(ends_obj, "d", n, "ends") ||
        !successor_buf.get<long long>(successor_obj, "qlL", 0, "successor") ||
        !length_buf.get<double>(length_obj, "d", 0, "length") ||
        !end_by_code_buf.get<double>(end_by_code_obj, "d", 1, "end_by_code") ||
        !code_edge_buf.get<long long>(code_edge_obj, "qlL", 1, "code_edge"))
        return nullptr;
    const Py_ssize_t n_lanes = successor_buf.view.len / 8;
    const Py_ssize_t n_ends = end_by_code_buf.view.len / 8;
    if (length_buf.view.len / 8 != n_lanes || n_ends != n_lanes + 1 ||
        code_edge_buf.view.len / 8 != n_lanes + 1) {
        PyErr_SetString(PyExc_ValueError, "successor and length need one entry per lane code, "
                        "end_by_code and code_edge one more");
        return nullptr;
    }
    long long* handles = handles_buf.data<long long>();
    double* speeds = speeds_buf.data<double>();
    double* pos = pos_buf.data<double>();
    long long* codes = codes_buf.data<long long>();
    double* ends = ends_buf.data<double>();
    const long long* successor = successor_buf.data<long long>();
    const double* length = length_buf.data<double>();
    const double* end_by_code = end_by_code_buf.data<double>();
    const long long* code_edge = code_edge_buf.data<long long>();
    Validity v;
    if (!validity(their_epoch, token, true, v) || !speeds_of(ids, n, handles, v, speeds))
        return nullptr;
    // every MSVehicle's handle is valid now; a row with handle 0 is read by id
    PyObject** items = PySequence_Fast_ITEMS(ids);
    auto lane_of_row = [&](Py_ssize_t i, long long& code, double& at) -> bool {
        if (handles[i]) {
            object_lane(reinterpret_cast<const void*>(handles[i]), code, at);
            return true;
        }
        Py_ssize_t len;
        const char* s = PyUnicode_AsUTF8AndSize(items[i], &len);
        if (!s) return false;
        lane_by_id(std::string(s, static_cast<size_t>(len)), code, at);
        return true;
    };
    std::vector<Py_ssize_t> rows;
    std::vector<long long> read_codes;
    std::vector<double> read_pos;
    Py_ssize_t moved = 0, checks = 0;
    Py_ssize_t next_check = first < 0 ? 0 : first;
    try {
        for (Py_ssize_t i = 0; i < n; ++i) {
            const double p = pos[i] + speeds[i] * dt;  // (built with -ffp-contract=off)
            pos[i] = p;
            bool reread = false;
            if (p >= ends[i]) {
                const long long c = codes[i];
                const long long nxt = 0 <= c && c < n_lanes ? successor[c] : -1;
                if (nxt >= 0 && p > length[c] && p - length[c] < end_by_code[nxt]) {
                    codes[i] = nxt;
                    pos[i] = p - length[c];
                    ends[i] = end_by_code[nxt];
                    ++moved;
                } else {
                    reread = true;
                }
            }
            const bool rotating = i == next_check;
            if (rotating) next_check += every;
            if (!reread && !rotating) continue;
            long long code;
            double at;
            if (!lane_of_row(i, code, at)) return nullptr;
            if (!reread) {  // the check
                ++checks;
                if (!(std::abs(at - pos[i]) > tol)) continue;
            }
            rows.push_back(i);
            read_codes.push_back(code);
            read_pos.push_back(at);
        }
    } catch (const std::exception& e) {
        PyErr_SetString(sumo_error ? sumo_error : PyExc_RuntimeError, e.what());
        return nullptr;
    }
    // check_rereads: all, before any is stored
    bool ok = true;
    for (size_t k = 0; k < rows.size() && ok; ++k) {
        const long long c = codes[rows[k]], rc = read_codes[k];
        if (c < 0 || rc < 0 || c >= n_lanes || rc >= n_lanes) continue;
        if (code_edge[c] == code_edge[rc])
            ok = !(std::abs(read_pos[k] - pos[rows[k]]) > tol);
        else
            ok = !(read_pos[k] > pos[rows[k]] - (end_by_code[c] + margin) + tol);
    }
    if (ok) {
        for (size_t k = 0; k < rows.size(); ++k) {
            const long long rc = read_codes[k];
            codes[rows[k]] = rc;
            pos[rows[k]] = read_pos[k];
            ends[rows[k]] = 0 <= rc && rc < n_lanes ? end_by_code[rc] : end_by_code[n_lanes];
        }
    }
    return Py_BuildValue("(LnnnO)", epoch, moved, checks,
                         static_cast<Py_ssize_t>(rows.size()), ok ? Py_True : Py_False);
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
    lane_objects_net = -1;  // found again at the next read_lanes_at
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
    Buffer codes_buf, pos_buf;
    if (!codes_buf.get<long long>(codes_obj, "qlL", n, "codes") ||
        !pos_buf.get<double>(pos_obj, "d", n, "pos"))
        return nullptr;
    long long* codes = codes_buf.data<long long>();
    double* pos = pos_buf.data<double>();
    if (!for_each_id(ids, [&](Py_ssize_t i, const std::string& id) {
            lane_by_id(id, codes[i], pos[i]);
        }))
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
// depart_info(ids, handles, codes, pos, speeds, epoch, token[, row]) -> the same, and,
// through the vehicle objects, each vehicle's handle, lane code, lane position and speed
// written at rows row, row + 1, ... (0 by default) of the buffers (the departures' reads
// in one call; the handles are found, none is taken as given).
PyObject* depart_info(PyObject*, PyObject* args) {
    PyObject* ids;
    PyObject* handles_obj = nullptr;
    PyObject* codes_obj = nullptr;
    PyObject* pos_obj = nullptr;
    PyObject* speeds_obj = nullptr;
    long long their_epoch = 0, token = 0;
    Py_ssize_t row = 0;
    if (!PyArg_ParseTuple(args, "O|OOOOLLn", &ids, &handles_obj, &codes_obj, &pos_obj,
                          &speeds_obj, &their_epoch, &token, &row))
        return nullptr;
    if (!type_of || !route_id_of || !route_of) {
        PyErr_SetString(PyExc_RuntimeError, "not bound");
        return nullptr;
    }
    if (!check_ids(ids)) return nullptr;
    if (row < 0) {
        PyErr_SetString(PyExc_ValueError, "row must be >= 0");
        return nullptr;
    }
    Py_ssize_t n = PySequence_Fast_GET_SIZE(ids);
    // the object reads: all four buffers, or none
    Buffer handles_buf, codes_buf, pos_buf, speeds_buf;
    const bool places = handles_obj != nullptr;
    if (places) {
        if (!speeds_obj) {
            PyErr_SetString(PyExc_TypeError, "handles, codes, pos and speeds go together");
            return nullptr;
        }
        Validity v;  // keeps the module's clock, lanes and listener current
        if (!object_read_start(ids, handles_obj, handles_buf, row) ||
            !codes_buf.get<long long>(codes_obj, "qlL", row + n, "codes") ||
            !pos_buf.get<double>(pos_obj, "d", row + n, "pos") ||
            !speeds_buf.get<double>(speeds_obj, "d", row + n, "speeds") ||
            !validity(their_epoch, token, false, v))
            return nullptr;
    }
    long long* handles = places ? handles_buf.data<long long>() + row : nullptr;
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
            const void* veh = object_of(id);
            handles[i] = reinterpret_cast<long long>(veh);
            if (veh) {
                speeds[i] = object_speed(veh);
                object_lane(veh, codes[i], pos[i]);
            } else {
                speeds[i] = getters[0](id);
                lane_by_id(id, codes[i], pos[i]);
            }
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
// lists of the last step, as lists of str, and libsumo::Simulation::getTime() (None
// without the vehicle objects bound), in one call.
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
        if (have_objects) now = objects.time();
    } catch (const std::exception& e) {
        PyErr_SetString(sumo_error ? sumo_error : PyExc_RuntimeError, e.what());
        failed = true;
    }
    if (failed || !lists[0] || !lists[1] || !lists[2] || !lists[3]) {
        for (PyObject* list : lists) Py_XDECREF(list);
        return nullptr;
    }
    if (!have_objects)
        return Py_BuildValue("(NNNNO)", lists[0], lists[1], lists[2], lists[3], Py_None);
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
     "bind(path, error_class, fatal_class, names) -> None or why the vehicle objects are "
     "not available: find libsumo's functions in the loaded module"},
    {"read", read, METH_VARARGS,
     "read(k, ids, out): out[i] = the k-th bound getter of ids[i]"},
    {"read_speeds", read_speeds, METH_VARARGS,
     "read_speeds(ids, handles, out, epoch, token) -> epoch: the speeds through the kept "
     "vehicle objects"},
    {"read_lanes_at", read_lanes_at, METH_VARARGS,
     "read_lanes_at(ids, handles, codes, pos, epoch, token[, rows]): read_lanes through "
     "the kept vehicle objects (with rows, a writable int64 array: of ids[rows], ids and "
     "handles being all the caller's rows)"},
    {"read_advance", read_advance, METH_VARARGS,
     "read_advance(ids, handles, speeds, pos, codes, ends, epoch, token, dt, first, every, "
     "margin, tol, successor, length, end_by_code, code_edge) -> (epoch, moved, checks, "
     "rereads, ok): read_speeds and the lane tracking of lane_reads='on-change' in one pass"},
    {"bind_lanes", bind_lanes, METH_VARARGS,
     "bind_lanes(lane_ids): the lane codes of read_lanes (code = index in lane_ids)"},
    {"read_lanes", read_lanes, METH_VARARGS,
     "read_lanes(ids, codes, pos): each vehicle's lane code (-1: unknown) and position"},
    {"depart_info", depart_info, METH_VARARGS,
     "depart_info(ids[, handles, codes, pos, speeds, epoch, token[, row]]) -> (type ids, "
     "route keys)"},
    {"events", events, METH_NOARGS,
     "events() -> (departed, arrived, starting teleport, ending teleport) id lists, and "
     "SUMO's time (None without the vehicle objects)"},
    {"step", step, METH_VARARGS,
     "step(time=0.0): libsumo::Simulation::step(time) with the GIL released"},
    {nullptr, nullptr, 0, nullptr}};

PyModuleDef module = {PyModuleDef_HEAD_INIT, "_sumo_direct",
                      "libsumo's C++ functions called directly (roadload.sim.adapter).", -1,
                      methods, nullptr, nullptr, nullptr, nullptr};

}  // namespace

PyMODINIT_FUNC PyInit__sumo_direct(void) { return PyModule_Create(&module); }
