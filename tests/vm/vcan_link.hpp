// Creating, removing and switching network interfaces from inside a VM test without starting
// `ip`: each process start costs seconds on the VM's emulated CPU. Root only (the VM runs as
// root). Every function returns false on failure with errno set.
#pragma once

#include <string>

namespace handgrid::vm {

bool add_vcan(const std::string& name);
bool delete_link(const std::string& name);
bool set_link_up(const std::string& name, bool up);
// The interface must be down: vcan refuses an MTU change while up.
bool set_mtu(const std::string& name, int mtu);

}  // namespace handgrid::vm
