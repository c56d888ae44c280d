package org.indoorar.data;

import org.indoorar.data.testing.TestPostgres;

/**
 * The facility database on a real PostgreSQL server (started by the tests; see {@link TestPostgres}):
 * the same migrations and code as on H2.
 */
class PostgresFacilityDatabaseTest extends FacilityDatabaseContract {
    @Override
    String newUrl() {
        return TestPostgres.newDatabase();
    }
}
