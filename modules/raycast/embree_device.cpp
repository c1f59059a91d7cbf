#include "raycast/embree_device.hpp"

#include <string>

#include "core/error.hpp"

namespace lidarmesh::raycast_detail {

namespace {

const char* errorName(RTCError code) {
    switch (code) {
        case RTC_ERROR_NONE:
            return "none";
        case RTC_ERROR_UNKNOWN:
            return "unknown error";
        case RTC_ERROR_INVALID_ARGUMENT:
            return "invalid argument";
        case RTC_ERROR_INVALID_OPERATION:
            return "invalid operation";
        case RTC_ERROR_OUT_OF_MEMORY:
            return "out of memory";
        case RTC_ERROR_UNSUPPORTED_CPU:
            return "unsupported CPU";
        case RTC_ERROR_CANCELLED:
            return "cancelled";
    }
    return "unrecognised error";
}

struct SharedDevice {
    RTCDevice device = rtcNewDevice(nullptr);
    ~SharedDevice() {
        if (device) rtcReleaseDevice(device);
    }
};

}  // namespace

RTCDevice retainSharedDevice() {
    static SharedDevice shared;
    if (!shared.device) {
        throw Error(std::string("Embree: cannot create a device: ") +
                    errorName(rtcGetDeviceError(nullptr)));
    }
    rtcRetainDevice(shared.device);
    return shared.device;
}

void throwOnDeviceError(RTCDevice device, const char* what) {
    const RTCError code = rtcGetDeviceError(device);
    if (code != RTC_ERROR_NONE) {
        throw Error(std::string("Embree: ") + what + " failed: " + errorName(code));
    }
}

}  // namespace lidarmesh::raycast_detail
