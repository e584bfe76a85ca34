// (being written: the independent checker)
namespace pbound { namespace check {} }
