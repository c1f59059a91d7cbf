# every key at its default
{}
