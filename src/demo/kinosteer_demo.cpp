// Placeholder replaced by the car demo below once the spaces exist.
int main() { return 0; }
