# Copies the ODE 0.16.x source into the build tree and applies react_c's changes to the copy
# (the source cache itself is never modified). Run by cmake/ode.cmake at configure time:
#
#   rc_patch_ode(SOURCE_DIR OUT_DIR)
#
# Each change names the exact text it replaces and fails the configure step if that text is not
# found, so a different ODE release is refused loudly instead of built half-patched. What the
# changes are for:
#  1. Worlds on threads. ODE's random generator (used by QuickStep to shuffle the constraint
#     order) is one process-wide variable; it becomes one per thread.
#  2. Worker threads that do not change the results. Each island's constraint shuffle starts from
#     its own seed: the world's step seed (dWorldSetIslandSeed, below) plus the island's index,
#     set on whichever thread steps the island; and each island is solved by one thread, so an
#     island's result does not depend on how many threads the world has. (Island 0 gets the
#     world seed itself: a world with one island steps exactly as before the change.)
#  3. Never kill the host. With an error or debug handler installed, dError and dDebug return
#     after calling it instead of calling exit() or abort(), and dICHECK no longer writes through
#     a null pointer after reporting.
#  4. No process-wide cache of geom position records. collision_kernel.cpp keeps one freed
#     dxPosR in a global slot shared by every world and thread, handed over with OU's inline
#     x86 assembler atomics. The hand-over is correct, but ThreadSanitizer cannot see assembler
#     atomics and reports a race whenever characters are made in two worlds on two threads at
#     once. Without the slot each record is one dAlloc/dFree (our allocator hooks); nothing else
#     changes.
#  5. Worlds that trade bodies. dBodyMoveToWorld and dJointMoveToWorld move an object from its
#     world's list to another world's, keeping all of its state: react_c steps characters that do
#     not touch in separate ODE worlds (on separate threads) and gathers the ones that touch into
#     one world, the lowest-numbered one of the group. And a world can leave the geoms of the
#     bodies it moves for later (dWorldSetDeferGeomMoved): dGeomMoved rewrites the lists of the
#     collision space that every world shares, so worlds stepped at once on several threads must
#     not call it; react_c calls it afterwards, on one thread, for the bodies in the order the
#     step moved them (the body-moved callback records them), as the step itself would have.
#  6. A hash space that does not allocate per collision pass. dxHashSpace::collide built its box
#     lists, its tested-pairs bit table, its hash table and one heap node per cell of every box
#     on each call (50-60 allocations per character per substep); they are now members of the
#     space, cleared and reused, the nodes taken from a pool reserved up front. The pairs and their
#     order are the same.

function(_rc_ode_replace file old new)
  file(READ "${file}" text)
  string(FIND "${text}" "${old}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "patch_ode: '${old}' not found in ${file}: not the ODE 0.16.x this build knows")
  endif()
  string(REPLACE "${old}" "${new}" text "${text}")
  file(WRITE "${file}" "${text}")
endfunction()

function(rc_patch_ode src out)
  set(stamp "${out}/.react_c_patched")
  file(SHA256 "${CMAKE_CURRENT_FUNCTION_LIST_FILE}" patch_hash)
  set(want "${src} ${patch_hash}")
  if(EXISTS "${stamp}")
    file(READ "${stamp}" have)
    if(have STREQUAL want)
      return()
    endif()
  endif()
  file(REMOVE_RECURSE "${out}")
  file(COPY "${src}/" DESTINATION "${out}")
  set(s "${out}/ode/src")

  # 1. the random generator's state, one per thread
  _rc_ode_replace("${s}/misc.cpp" "static volatile duint32 seed = 0;"
    "/* react_c: one generator per thread (worlds stepped on different threads share nothing) */\nstatic thread_local duint32 seed = 0;")

  # 2. per-island seeds, one thread per island
  _rc_ode_replace("${s}/objects.h" "    void* userdata;\n\n    dxWorld();"
    "    void* userdata;\n    duint32 rc_island_seed; // react_c: the seed of island 0 in this step (dWorldSetIslandSeed)\n\n    dxWorld();")
  _rc_ode_replace("${s}/objects.cpp" "    userdata(0)\n{"
    "    userdata(0),\n    rc_island_seed(0)\n{")
  _rc_ode_replace("${s}/util.cpp"
    "        unsigned stepperAllowedThreadCount = islandsAllowedThreadCount; // For now, set stepper allowed threads equal to island stepping threads"
    "        unsigned stepperAllowedThreadCount = 1U; // react_c: one thread per island, so an island's result does not depend on the thread count")
  _rc_ode_replace("${s}/util.cpp"
    "void dxIslandsProcessingCallContext::ThreadedProcessIslandStepper(dxSingleIslandCallContext *stepperCallContext)\n{\n    m_stepper(&stepperCallContext->m_stepperCallContext);\n}"
    "void dxIslandsProcessingCallContext::ThreadedProcessIslandStepper(dxSingleIslandCallContext *stepperCallContext)\n{\n    // react_c: the island's own seed (m_islandIndex is one past the island being stepped)\n    dRandSetSeed((unsigned long)(m_world->rc_island_seed + (duint32)(stepperCallContext->m_islandIndex - 1) * (duint32)0x9E3779B9u));\n    m_stepper(&stepperCallContext->m_stepperCallContext);\n}\n\nextern \"C\" void dWorldSetIslandSeed(dWorldID w, unsigned long seed)\n{\n    w->rc_island_seed = (duint32)seed;\n}")

  # 3. handlers return; nothing exits, aborts or writes through a null pointer
  file(READ "${s}/error.cpp" text)
  string(REPLACE "    if (error_function) error_function (num,msg,ap);" "    if (error_function) { error_function (num,msg,ap); va_end (ap); return; } // react_c: the host lives on" text "${text}")
  string(REPLACE "    if (debug_function) debug_function (num,msg,ap);" "    if (debug_function) { debug_function (num,msg,ap); va_end (ap); return; } // react_c: the host lives on" text "${text}")
  string(REGEX MATCHALL "the host lives on" n "${text}")
  list(LENGTH n count)
  if(NOT count EQUAL 4) # dError and dDebug, for unix and for Windows
    message(FATAL_ERROR "patch_ode: error.cpp's handler calls not found as expected (${count} of 4)")
  endif()
  file(WRITE "${s}/error.cpp" "${text}")
  # ...so they are no longer noreturn: code after a call to them must be compiled (and run)
  _rc_ode_replace("${out}/include/ode/error.h" "ODE_API void ODE_NORETURN dError (int num, const char *msg, ...);"
    "ODE_API void dError (int num, const char *msg, ...); /* react_c: returns after the handler */")
  _rc_ode_replace("${out}/include/ode/error.h" "ODE_API void ODE_NORETURN dDebug (int num, const char *msg, ...);"
    "ODE_API void dDebug (int num, const char *msg, ...); /* react_c: returns after the handler */")
  _rc_ode_replace("${s}/error.h"
    "      \"assertion \\\"\" #a \"\\\" failed in %s() [%s:%u]\",__FUNCTION__,__FILE__,__LINE__); *(int *)0 = 0; } }"
    "      \"assertion \\\"\" #a \"\\\" failed in %s() [%s:%u]\",__FUNCTION__,__FILE__,__LINE__); } } /* react_c: reported, no null write */")
  _rc_ode_replace("${s}/error.h"
    "      \"assertion \\\"\" #a \"\\\" failed in %s:%u\",__FILE__,__LINE__); *(int *)0 = 0; } }"
    "      \"assertion \\\"\" #a \"\\\" failed in %s:%u\",__FILE__,__LINE__); } } /* react_c: reported, no null write */")

  # 4. no global dxPosR slot (four guarded blocks: the slot, its take, its give, its clear)
  file(READ "${s}/collision_kernel.cpp" text)
  string(REGEX MATCHALL "#if dATOMICS_ENABLED" n "${text}")
  list(LENGTH n count)
  if(NOT count EQUAL 4)
    message(FATAL_ERROR "patch_ode: collision_kernel.cpp's dxPosR cache not found as expected (${count} of 4)")
  endif()
  string(REPLACE "#if dATOMICS_ENABLED" "#if 0 /* react_c: no process-wide dxPosR slot */" text "${text}")
  file(WRITE "${s}/collision_kernel.cpp" "${text}")

  # 5. moving bodies and joints between worlds; geoms moved after the step
  _rc_ode_replace("${s}/objects.h" "    duint32 rc_island_seed; // react_c: the seed of island 0 in this step (dWorldSetIslandSeed)\n"
    "    duint32 rc_island_seed; // react_c: the seed of island 0 in this step (dWorldSetIslandSeed)\n    int rc_defer_moved; // react_c: the step leaves dGeomMoved to the caller (dWorldSetDeferGeomMoved)\n")
  _rc_ode_replace("${s}/objects.cpp" "    rc_island_seed(0)\n{" "    rc_island_seed(0),\n    rc_defer_moved(0)\n{")
  _rc_ode_replace("${s}/util.cpp" "    for (dxGeom *geom = b->geom; geom; geom = dGeomGetBodyNext (geom)) {\n        world_process_context->LockForStepbodySerialization();"
    "    for (dxGeom *geom = b->world->rc_defer_moved ? NULL : b->geom; geom; geom = dGeomGetBodyNext (geom)) { // react_c: unless deferred\n        world_process_context->LockForStepbodySerialization();")
  file(APPEND "${s}/ode.cpp" "
// react_c: moves a body or a joint to another world's list; the object keeps all of its state.
// The caller moves each body's joints along with it (a joint joins bodies of one world).
extern \"C\" void dBodyMoveToWorld (dBodyID b, dWorldID w)
{
    if (b->world == w) return;
    removeObjectFromList (b);
    b->world->nb--;
    addObjectToList (b,(dObject **) &w->firstbody);
    w->nb++;
    b->world = w;
}

extern \"C\" void dJointMoveToWorld (dJointID j, dWorldID w)
{
    if (j->world == w) return;
    removeObjectFromList (j);
    j->world->nj--;
    addObjectToList (j,(dObject **) &w->firstjoint);
    w->nj++;
    j->world = w;
}

extern \"C\" void dWorldSetDeferGeomMoved (dWorldID w, int defer)
{
    w->rc_defer_moved = defer;
}
")

  # 6. the hash space's collide reuses its working memory
  set(f "${s}/collision_space.cpp")
  _rc_ode_replace("${f}" "    // put in a \"big objects\" list instead of a hash table\n\n    dxHashSpace (dSpaceID _space);"
    "    // put in a \"big objects\" list instead of a hash table\n    // react_c: collide's working memory, kept and reused (no allocation once it is big enough)\n    std::vector<dxAABB> rc_hash_boxes, rc_big_boxes;\n    std::vector<uint8> rc_tested;\n    std::vector<Node*> rc_table;\n    std::vector<Node> rc_nodes;\n\n    dxHashSpace (dSpaceID _space);")
  _rc_ode_replace("${f}" "    AABBlist hash_boxes; // list of AABBs in hash table\n    AABBlist big_boxes; // list of AABBs too big for hash table\n"
    "    AABBlist &hash_boxes = rc_hash_boxes; // list of AABBs in hash table (react_c: kept)\n    AABBlist &big_boxes = rc_big_boxes; // list of AABBs too big for hash table (react_c: kept)\n    hash_boxes.clear();\n    big_boxes.clear();\n")
  _rc_ode_replace("${f}" "    std::vector<uint8> tested(n * tested_rowsize);"
    "    std::vector<uint8> &tested = rc_tested; // react_c: kept\n    tested.assign(n * tested_rowsize, 0);")
  _rc_ode_replace("${f}" "    HashTable table(sz);"
    "    HashTable &table = rc_table; // react_c: kept\n    table.assign(sz, (Node*)0);\n    // react_c: the nodes come from a kept pool, reserved for every cell first (so it never moves)\n    rc_nodes.clear();\n    {\n        sizeint cells = 0;\n        for (AABBlist::iterator a = hash_boxes.begin(); a != hash_boxes.end(); ++a)\n            cells += (sizeint)(a->dbounds[1] - a->dbounds[0] + 1) * (sizeint)(a->dbounds[3] - a->dbounds[2] + 1) * (sizeint)(a->dbounds[5] - a->dbounds[4] + 1);\n        if (rc_nodes.capacity() < cells) rc_nodes.reserve(cells);\n    }")
  _rc_ode_replace("${f}" "                    Node *node = new Node;"
    "                    rc_nodes.push_back(Node());\n                    Node *node = &rc_nodes.back(); // react_c: from the pool")
  _rc_ode_replace("${f}" "    // deallocate table\n    const HashTable::iterator tableend = table.end();\n    for (HashTable::iterator el = table.begin(); el != tableend; ++el)\n        for (Node* node = *el; node; ) {\n            Node* next = node->next;\n            delete node;\n            node = next;\n        }\n"
    "    // react_c: the nodes stay in rc_nodes for the next call\n")

  file(WRITE "${stamp}" "${want}")
endfunction()
