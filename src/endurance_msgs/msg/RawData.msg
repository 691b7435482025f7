# Bytes exchanged with a device, exactly as they crossed the transport, so a bag of raw data can be
# re-parsed after a parser fix. header.stamp = host time the bytes were read (or written).
uint8 DIRECTION_IN = 0           # device -> host
uint8 DIRECTION_OUT = 1          # host -> device

Header header
string device                    # driver name, e.g. "dvl", "ahrs", "depth_fwd"
string protocol                  # mip, pd0, paro, psimssb, pa500, sonde, copley
uint8 direction                  # DIRECTION_*
uint8[] data                     # raw bytes
