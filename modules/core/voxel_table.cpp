#include "core/voxel_table.hpp"

namespace lidarmesh {

namespace {
constexpr std::size_t npos = ~std::size_t{0};
}

std::size_t VoxelTable::position(std::uint64_t key) const {
    for (std::size_t i = home(key);; i = (i + 1) & mask_) {
        if (entries_[i].key == key) return i;
        if (entries_[i].key == kEmpty) return npos;
    }
}

std::pair<std::uint32_t, bool> VoxelTable::insert(const Voxel& v, std::uint32_t slot) {
    // At most half full: probe sequences stay a few entries long.
    if (2 * (size_ + 1) > entries_.size()) rehash(2 * entries_.size());
    const std::uint64_t key = pack(v);
    for (std::size_t i = home(key);; i = (i + 1) & mask_) {
        Entry& e = entries_[i];
        if (e.key == key) return {e.slot, false};
        if (e.key == kEmpty) {
            e = {key, slot};
            ++size_;
            return {slot, true};
        }
    }
}

void VoxelTable::assign(const Voxel& v, std::uint32_t slot) {
    const std::size_t i = position(pack(v));
    if (i != npos) entries_[i].slot = slot;
}

void VoxelTable::erase(const Voxel& v) {
    std::size_t hole = position(pack(v));
    if (hole == npos) return;
    // Backward shift (Knuth's Algorithm R): move each later entry of the run into the hole
    // unless its home lies cyclically in (hole, j], where it must stay to remain reachable.
    for (std::size_t j = (hole + 1) & mask_; entries_[j].key != kEmpty; j = (j + 1) & mask_) {
        const std::size_t h = home(entries_[j].key);
        const bool stays = hole <= j ? (hole < h && h <= j) : (hole < h || h <= j);
        if (stays) continue;
        entries_[hole] = entries_[j];
        hole = j;
    }
    entries_[hole].key = kEmpty;
    --size_;
}

void VoxelTable::rehash(std::size_t capacity) {
    std::vector<Entry> old = std::move(entries_);
    entries_.assign(capacity, Entry{kEmpty, kNone});
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    size_ = 0;
    for (const Entry& e : old) {
        if (e.key == kEmpty) continue;
        for (std::size_t i = home(e.key);; i = (i + 1) & mask_) {
            if (entries_[i].key == kEmpty) {
                entries_[i] = e;
                ++size_;
                break;
            }
        }
    }
}

}  // namespace lidarmesh
