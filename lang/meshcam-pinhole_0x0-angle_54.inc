mesh{
}
