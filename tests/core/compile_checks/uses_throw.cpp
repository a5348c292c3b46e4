// Must NOT compile with the core's flags (-fno-exceptions): a CTest case expects the failure.
int checked(int v) {
  if (v < 0) throw v;
  return v;
}
