#pragma once
// The process-wide Embree device. Creating a device spins up Embree's task system, so every
// EmbreeScene shares one; each scene retains it, so it outlives the last scene whatever the
// order of static destruction.

#include <embree3/rtcore.h>

namespace lidarmesh::raycast_detail {

// A retained handle to the shared device; the caller releases it with rtcReleaseDevice.
// Throws lidarmesh::Error if Embree cannot create a device (e.g. an unsupported CPU).
RTCDevice retainSharedDevice();

// Throws lidarmesh::Error naming `what` and Embree's last error code, if there is one.
void throwOnDeviceError(RTCDevice device, const char* what);

}  // namespace lidarmesh::raycast_detail
