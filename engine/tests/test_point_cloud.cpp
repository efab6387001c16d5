#include "check.hpp"
int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
