require("mip-cmdline")
