#include <iostream>
int main() { std::cout << "graspbox-cli\n"; return 0; }
