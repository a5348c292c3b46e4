# The PNG encoder alone (libpng's simplified API): raw 8-bit rows to a file. Used by the map
# writers (app/maps) and the run pictures (app/render), so neither includes the other.
find_package(PNG REQUIRED)  # libpng-dev
fastnav_add_module(png
  SOURCES src/png_pixels.cpp
  PRIVATE_DEPENDS PNG::PNG)
