<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>ArchiveMessages</name>
    <message>
        <source>This test is not in the archive.</source>
        <translation>This test is not in the archive.</translation>
    </message>
    <message>
        <source>This test was replaced by a newer version or voided. Amend or void its current version.</source>
        <translation>This test was replaced by a newer version or voided. Amend or void its current version.</translation>
    </message>
    <message>
        <source>This test cannot be archived.</source>
        <translation>This test cannot be archived.</translation>
    </message>
    <message>
        <source>The disk that holds the archive is full. Nothing was saved and the archive is unchanged. Free some space and save again.</source>
        <translation>The disk that holds the archive is full. Nothing was saved and the archive is unchanged. Free some space and save again.</translation>
    </message>
    <message>
        <source>The archive cannot be written: its folder is read-only. Nothing was saved. Choose another archive folder in Preferences, or ask for write access.</source>
        <translation>The archive cannot be written: its folder is read-only. Nothing was saved. Choose another archive folder in Preferences, or ask for write access.</translation>
    </message>
    <message>
        <source>Another program kept the archive locked. Nothing was saved; try again in a moment.</source>
        <translation>Another program kept the archive locked. Nothing was saved; try again in a moment.</translation>
    </message>
    <message>
        <source>The archive database is damaged. Check it with &apos;brakelab-cli archive verify&apos; and restore it from a backup.</source>
        <translation>The archive database is damaged. Check it with &apos;brakelab-cli archive verify&apos; and restore it from a backup.</translation>
    </message>
    <message>
        <source>The archive folder holds a file that is not a BrakeLab archive. Choose another archive folder in Preferences.</source>
        <translation>The archive folder holds a file that is not a BrakeLab archive. Choose another archive folder in Preferences.</translation>
    </message>
    <message>
        <source>The archive was made by a newer version of BrakeLab. Update BrakeLab to use it.</source>
        <translation>The archive was made by a newer version of BrakeLab. Update BrakeLab to use it.</translation>
    </message>
    <message>
        <source>A file changed on the disk after it was read: its SHA-256 no longer matches. It was not archived; open the log again.</source>
        <translation>A file changed on the disk after it was read: its SHA-256 no longer matches. It was not archived; open the log again.</translation>
    </message>
    <message>
        <source>The archive could not be read or written.</source>
        <translation>The archive could not be read or written.</translation>
    </message>
    <message>
        <source>The archive server does not allow this to your login. Saving needs the role of an operator, amending and voiding that of a supervisor; ask the station&apos;s administrator.</source>
        <translation>The archive server does not allow this to your login. Saving needs the role of an operator, amending and voiding that of a supervisor; ask the station&apos;s administrator.</translation>
    </message>
    <message>
        <source>The archive server needs the password of your login.</source>
        <translation>The archive server needs the password of your login.</translation>
    </message>
    <message>
        <source>These logs with this form are already archived as test %1. Nothing was saved. A corrected test is saved as an amendment of test %1.</source>
        <translation>These logs with this form are already archived as test %1. Nothing was saved. A corrected test is saved as an amendment of test %1.</translation>
    </message>
    <message>
        <source>Test %1 (version %2) was not uploaded: an earlier version of it was not.</source>
        <translation>Test %1 (version %2) was not uploaded: an earlier version of it was not.</translation>
    </message>
    <message>
        <source>The void mark %1 was not uploaded: %2</source>
        <translation>The void mark %1 was not uploaded: %2</translation>
    </message>
    <message>
        <source>Test %1 (version %2) was not uploaded: %3</source>
        <translation>Test %1 (version %2) was not uploaded: %3</translation>
    </message>
    <message>
        <source>The station server&apos;s database holds no BrakeLab archive, or the server has no database of that name. Check the address in Preferences, or ask the station&apos;s administrator to create the archive there.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ReportActions</name>
    <message>
        <source>The station key %1 cannot be used to seal the record: %2 Fix or clear it in Preferences.</source>
        <translation>The station key %1 cannot be used to seal the record: %2 Fix or clear it in Preferences.</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::ArchiveActions</name>
    <message>
        <source>Save to a&amp;rchive</source>
        <translation>Save to a&amp;rchive</translation>
    </message>
    <message>
        <source>Keep this test in the station archive: the logs, the record and every result, unchangeable</source>
        <translation>Keep this test in the station archive: the logs, the record and every result, unchangeable</translation>
    </message>
    <message>
        <source>Arc&amp;hive…</source>
        <translation>Arc&amp;hive…</translation>
    </message>
    <message>
        <source>Find, open, reprint, amend or void archived tests</source>
        <translation>Find, open, reprint, amend or void archived tests</translation>
    </message>
    <message numerus="yes">
        <source>%n earlier test(s) of this vehicle in the archive</source>
        <translation>
            <numerusform>%n earlier test of this vehicle in the archive</numerusform>
            <numerusform>%n earlier tests of this vehicle in the archive</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot save to the archive</source>
        <translation>Cannot save to the archive</translation>
    </message>
    <message>
        <source>The record could not be printed: %1</source>
        <translation>The record could not be printed: %1</translation>
    </message>
    <message>
        <source>Saving to the archive…</source>
        <translation>Saving to the archive…</translation>
    </message>
    <message>
        <source>Saved to the archive as test %1</source>
        <translation>Saved to the archive as test %1</translation>
    </message>
    <message>
        <source>Save to archive</source>
        <translation>Save to archive</translation>
    </message>
    <message>
        <source>This test is not in the station archive yet. Save it there now, with its logs and the record as printed?</source>
        <translation>This test is not in the station archive yet. Save it there now, with its logs and the record as printed?</translation>
    </message>
    <message>
        <source>This test was archived as test %1 and has changed since. Save it as a new test, or as an amendment of test %1 (a new version that replaces it; test %1 stays in the archive)?</source>
        <translation>This test was archived as test %1 and has changed since. Save it as a new test, or as an amendment of test %1 (a new version that replaces it; test %1 stays in the archive)?</translation>
    </message>
    <message>
        <source>Save as a new test</source>
        <translation>Save as a new test</translation>
    </message>
    <message>
        <source>Amend test %1</source>
        <translation>Amend test %1</translation>
    </message>
    <message>
        <source>Reason for the amendment of test %1:</source>
        <translation>Reason for the amendment of test %1:</translation>
    </message>
    <message>
        <source>Saved to the archive as test %1 (version %2), which replaces test %3</source>
        <translation>Saved to the archive as test %1 (version %2), which replaces test %3</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::ArchiveListModel</name>
    <message>
        <source>Pass</source>
        <translation>Pass</translation>
    </message>
    <message>
        <source>Fail</source>
        <translation>Fail</translation>
    </message>
    <message>
        <source>Invalid</source>
        <translation>Invalid</translation>
    </message>
    <message>
        <source>Not judged</source>
        <translation>Not judged</translation>
    </message>
    <message>
        <source>Test %1 is void (see its details)</source>
        <translation>Test %1 is void (see its details)</translation>
    </message>
    <message>
        <source>Test %1, version %2</source>
        <translation>Test %1, version %2</translation>
    </message>
    <message>
        <source>Void</source>
        <translation>Void</translation>
    </message>
    <message>
        <source>Amended</source>
        <translation>Amended</translation>
    </message>
    <message>
        <source>Test date</source>
        <translation>Test date</translation>
    </message>
    <message>
        <source>Plate</source>
        <translation>Plate</translation>
    </message>
    <message>
        <source>VIN</source>
        <translation>VIN</translation>
    </message>
    <message>
        <source>Make and model</source>
        <translation>Make and model</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Operator</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>Site</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Runs</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Synced</source>
        <translation>Synced</translation>
    </message>
    <message>
        <source>%1, synced</source>
        <translation>%1, synced</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::ArchiveWindow</name>
    <message>
        <source>Archive: %1</source>
        <translation>Archive: %1</translation>
    </message>
    <message>
        <source>Searching…</source>
        <translation>Searching…</translation>
    </message>
    <message>
        <source>No test saved yet: File &gt; Save to archive keeps the first one here</source>
        <translation>No test saved yet: File &gt; Save to archive keeps the first one here</translation>
    </message>
    <message>
        <source>The newest 500 tests that match; narrow the search</source>
        <translation>The newest 500 tests that match; narrow the search</translation>
    </message>
    <message numerus="yes">
        <source>%n test(s)</source>
        <translation>
            <numerusform>%n test</numerusform>
            <numerusform>%n tests</numerusform>
        </translation>
    </message>
    <message>
        <source>Test %1, version %2</source>
        <translation>Test %1, version %2</translation>
    </message>
    <message>
        <source>Void since %1, by %2: %3</source>
        <translation>Void since %1, by %2: %3</translation>
    </message>
    <message>
        <source>Replaced by test %1: this version is kept unchanged.</source>
        <translation>Replaced by test %1: this version is kept unchanged.</translation>
    </message>
    <message>
        <source>Amends test %1 (%2, by %3)</source>
        <translation>Amends test %1 (%2, by %3)</translation>
    </message>
    <message>
        <source>Plate</source>
        <translation>Plate</translation>
    </message>
    <message>
        <source>VIN</source>
        <translation>VIN</translation>
    </message>
    <message>
        <source>Make and model</source>
        <translation>Make and model</translation>
    </message>
    <message>
        <source>Test date</source>
        <translation>Test date</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>Site</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Operator</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>Station</translation>
    </message>
    <message>
        <source>Reviewer</source>
        <translation>Reviewer</translation>
    </message>
    <message>
        <source>GB 7258 preset</source>
        <translation>GB 7258 preset</translation>
    </message>
    <message>
        <source>none (no verdict)</source>
        <translation>none (no verdict)</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <source>Saved</source>
        <translation>Saved</translation>
    </message>
    <message>
        <source>%1 by %2</source>
        <translation>%1 by %2</translation>
    </message>
    <message>
        <source>Runs as saved</source>
        <translation>Runs as saved</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <source>Files (SHA-256)</source>
        <translation>Files (SHA-256)</translation>
    </message>
    <message>
        <source>Printed record</source>
        <translation>Printed record</translation>
    </message>
    <message>
        <source>Versions of this test</source>
        <translation>Versions of this test</translation>
    </message>
    <message>
        <source>Version %1: test %2, saved %3</source>
        <translation>Version %1: test %2, saved %3</translation>
    </message>
    <message>
        <source>Cannot open the test</source>
        <translation>Cannot open the test</translation>
    </message>
    <message>
        <source>Export the test into a folder</source>
        <translation>Export the test into a folder</translation>
    </message>
    <message>
        <source>Cannot export the test</source>
        <translation>Cannot export the test</translation>
    </message>
    <message>
        <source>Exported to %1: %2</source>
        <translation>Exported to %1: %2</translation>
    </message>
    <message>
        <source>Reprint the archived record</source>
        <translation>Reprint the archived record</translation>
    </message>
    <message>
        <source>Cannot reprint the record</source>
        <translation>Cannot reprint the record</translation>
    </message>
    <message>
        <source>%1 could not be written: %2</source>
        <translation>%1 could not be written: %2</translation>
    </message>
    <message>
        <source>The archived record of test %1 was written to %2</source>
        <translation>The archived record of test %1 was written to %2</translation>
    </message>
    <message>
        <source>No print service (CUPS lp) was found: the archived record is open in the PDF viewer; print it from there</source>
        <translation>No print service (CUPS lp) was found: the archived record is open in the PDF viewer; print it from there</translation>
    </message>
    <message>
        <source>Record of test %1</source>
        <translation>Record of test %1</translation>
    </message>
    <message>
        <source>The print service refused the record: %1</source>
        <translation>The print service refused the record: %1</translation>
    </message>
    <message>
        <source>The archived record of test %1 was sent to the printer %2</source>
        <translation>The archived record of test %1 was sent to the printer %2</translation>
    </message>
    <message>
        <source>(default)</source>
        <translation>(default)</translation>
    </message>
    <message>
        <source>Void test %1</source>
        <translation>Void test %1</translation>
    </message>
    <message>
        <source>A void test stays in the archive, marked void with the reason, who and when. It cannot be undone.</source>
        <translation>A void test stays in the archive, marked void with the reason, who and when. It cannot be undone.</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Reason</translation>
    </message>
    <message>
        <source>Voided by</source>
        <translation>Voided by</translation>
    </message>
    <message>
        <source>Void the test</source>
        <translation>Void the test</translation>
    </message>
    <message>
        <source>Cannot void the test</source>
        <translation>Cannot void the test</translation>
    </message>
    <message>
        <source>Test %1 is void</source>
        <translation>Test %1 is void</translation>
    </message>
    <message>
        <source>Cannot amend the test</source>
        <translation>Cannot amend the test</translation>
    </message>
    <message>
        <source>Amend test %1</source>
        <translation>Amend test %1</translation>
    </message>
    <message>
        <source>The amendment is saved as a new version of the test, linked to this one, which stays in the archive unchanged. The archived logs are evaluated again with the corrected data and a new record is printed.</source>
        <translation>The amendment is saved as a new version of the test, linked to this one, which stays in the archive unchanged. The archived logs are evaluated again with the corrected data and a new record is printed.</translation>
    </message>
    <message>
        <source>Inspection body</source>
        <translation>Inspection body</translation>
    </message>
    <message>
        <source>Reason for the amendment</source>
        <translation>Reason for the amendment</translation>
    </message>
    <message>
        <source>Amended by</source>
        <translation>Amended by</translation>
    </message>
    <message>
        <source>Save the amendment</source>
        <translation>Save the amendment</translation>
    </message>
    <message>
        <source>Evaluating the archived logs with the corrected data…</source>
        <translation>Evaluating the archived logs with the corrected data…</translation>
    </message>
    <message>
        <source>Saved as test %1, which replaces test %2</source>
        <translation>Saved as test %1, which replaces test %2</translation>
    </message>
    <message>
        <source>Archive — BrakeLab</source>
        <translation>Archive — BrakeLab</translation>
    </message>
    <message>
        <source>&amp;Search</source>
        <translation>&amp;Search</translation>
    </message>
    <message>
        <source>Plate, VIN, make and model, operator or site</source>
        <translation>Plate, VIN, make and model, operator or site</translation>
    </message>
    <message>
        <source>From</source>
        <translation>From</translation>
    </message>
    <message>
        <source>to</source>
        <translation>to</translation>
    </message>
    <message>
        <source>&amp;Verdict</source>
        <translation>&amp;Verdict</translation>
    </message>
    <message>
        <source>All</source>
        <translation>All</translation>
    </message>
    <message>
        <source>&amp;Open in the session</source>
        <translation>&amp;Open in the session</translation>
    </message>
    <message>
        <source>Load the test&apos;s logs, form and settings into the main window (the results are checked against the archived ones)</source>
        <translation>Load the test&apos;s logs, form and settings into the main window (the results are checked against the archived ones)</translation>
    </message>
    <message>
        <source>&amp;Reprint record…</source>
        <translation>&amp;Reprint record…</translation>
    </message>
    <message>
        <source>&amp;Export…</source>
        <translation>&amp;Export…</translation>
    </message>
    <message>
        <source>Write the raw logs, record.pdf and results.json into a folder</source>
        <translation>Write the raw logs, record.pdf and results.json into a folder</translation>
    </message>
    <message>
        <source>&amp;Amend…</source>
        <translation>&amp;Amend…</translation>
    </message>
    <message>
        <source>Correct the test: a new version that replaces this one, which is kept</source>
        <translation>Correct the test: a new version that replaces this one, which is kept</translation>
    </message>
    <message>
        <source>&amp;Void…</source>
        <translation>&amp;Void…</translation>
    </message>
    <message>
        <source>Mark the test void, with a reason; it stays in the archive</source>
        <translation>Mark the test void, with a reason; it stays in the archive</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Refresh</translation>
    </message>
    <message>
        <source>Uploading to the station server…</source>
        <translation>Uploading to the station server…</translation>
    </message>
    <message>
        <source>Not synced</source>
        <translation>Not synced</translation>
    </message>
    <message>
        <source>Cannot sync with the station server</source>
        <translation>Cannot sync with the station server</translation>
    </message>
    <message>
        <source>Synced with %1: %2 uploaded, %3 already on the server.</source>
        <translation>Synced with %1: %2 uploaded, %3 already on the server.</translation>
    </message>
    <message>
        <source>Some tests were not uploaded</source>
        <translation>Some tests were not uploaded</translation>
    </message>
    <message numerus="yes">
        <source>The station server did not take %n test(s). Amendments and voids are uploaded by a supervisor&apos;s login; ask the station&apos;s supervisor to sync this computer.</source>
        <translation>
            <numerusform>The station server did not take %n test. Amendments and voids are uploaded by a supervisor&apos;s login; ask the station&apos;s supervisor to sync this computer.</numerusform>
            <numerusform>The station server did not take %n tests. Amendments and voids are uploaded by a supervisor&apos;s login; ask the station&apos;s supervisor to sync this computer.</numerusform>
        </translation>
    </message>
    <message>
        <source>Server login</source>
        <translation>Server login</translation>
    </message>
    <message>
        <source>&amp;Sync to station server</source>
        <translation>&amp;Sync to station server</translation>
    </message>
    <message>
        <source>Upload the tests of this computer&apos;s archive that the station server %1 does not hold yet; nothing is uploaded twice</source>
        <translation>Upload the tests of this computer&apos;s archive that the station server %1 does not hold yet; nothing is uploaded twice</translation>
    </message>
    <message>
        <source>Signed</source>
        <translation>Signed</translation>
    </message>
    <message>
        <source>by the station key %1</source>
        <translation>by the station key %1</translation>
    </message>
    <message>
        <source>INVALID: changed after the station key %1 signed it</source>
        <translation>INVALID: changed after the station key %1 signed it</translation>
    </message>
    <message>
        <source>Discard the changes</source>
        <translation>Discard the changes</translation>
    </message>
    <message>
        <source>What was typed into this dialog is lost. Discard it?</source>
        <translation>What was typed into this dialog is lost. Discard it?</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Close</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Reprint a void test</source>
        <translation>Reprint a void test</translation>
    </message>
    <message>
        <source>Test %1 is void since %2 (voided by %3: %4).

Its record is printed anew with VOID across every page, with the reason, the date and who voided it. Reprint it?</source>
        <translation>Test %1 is void since %2 (voided by %3: %4).

Its record is printed anew with VOID across every page, with the reason, the date and who voided it. Reprint it?</translation>
    </message>
    <message>
        <source>Print the archived record exactly as it was issued; a void test&apos;s record is printed anew, marked VOID on every page</source>
        <translation>Print the archived record exactly as it was issued; a void test&apos;s record is printed anew, marked VOID on every page</translation>
    </message>
    <message>
        <source>The archived inspection data or settings of this test cannot be read.

%1</source>
        <translation>The archived inspection data or settings of this test cannot be read.

%1</translation>
    </message>
    <message>
        <source>The station key is locked: this archive can be read, but no test can be saved, amended or voided until the key is unlocked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Unlock the station key…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>brakelab::ui::ArchiveWorker</name>
    <message>
        <source>Password of the archive server</source>
        <translation>Password of the archive server</translation>
    </message>
    <message>
        <source>The archive server %1 asks for the password of the login %2. BrakeLab keeps it until it is closed and never saves it.</source>
        <translation>The archive server %1 asks for the password of the login %2. BrakeLab keeps it until it is closed and never saves it.</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::HeavyVehicleForm</name>
    <message>
        <source>Heavy-vehicle data (ISO 15037-2 Annex A and B, optional)</source>
        <translation>Heavy-vehicle data (ISO 15037-2 Annex A and B, optional)</translation>
    </message>
    <message>
        <source>Printed as extra pages of the record when filled in</source>
        <translation>Printed as extra pages of the record when filled in</translation>
    </message>
    <message>
        <source>Axles</source>
        <translation>Axles</translation>
    </message>
    <message>
        <source>Shown</source>
        <translation>Shown</translation>
    </message>
    <message>
        <source> (Annex B)</source>
        <translation> (Annex B)</translation>
    </message>
    <message>
        <source> (Annex A)</source>
        <translation> (Annex A)</translation>
    </message>
    <message>
        <source>axle %1</source>
        <translation>axle %1</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>not given</translation>
    </message>
    <message>
        <source>Yes</source>
        <translation>Yes</translation>
    </message>
    <message>
        <source>No</source>
        <translation>No</translation>
    </message>
    <message>
        <source>Axle %1</source>
        <translation>Axle %1</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::InspectionFormWidget</name>
    <message>
        <source>Vehicle</source>
        <translation>Vehicle</translation>
    </message>
    <message>
        <source>Test conditions</source>
        <translation>Test conditions</translation>
    </message>
    <message>
        <source>Limits and operator</source>
        <translation>Limits and operator</translation>
    </message>
    <message>
        <source>Plate number</source>
        <translation>Plate number</translation>
    </message>
    <message>
        <source>VIN</source>
        <translation>VIN</translation>
    </message>
    <message>
        <source>Make and model</source>
        <translation>Make and model</translation>
    </message>
    <message>
        <source>Transmission</source>
        <translation>Transmission</translation>
    </message>
    <message>
        <source>Vehicle length</source>
        <translation>Vehicle length</translation>
    </message>
    <message>
        <source>Vehicle width</source>
        <translation>Vehicle width</translation>
    </message>
    <message>
        <source>Test site</source>
        <translation>Test site</translation>
    </message>
    <message>
        <source>Date and time</source>
        <translation>Date and time</translation>
    </message>
    <message>
        <source>Ambient temperature</source>
        <translation>Ambient temperature</translation>
    </message>
    <message>
        <source>Wind speed</source>
        <translation>Wind speed</translation>
    </message>
    <message>
        <source>Relative humidity</source>
        <translation>Relative humidity</translation>
    </message>
    <message>
        <source>Nominal braking speed</source>
        <translation>Nominal braking speed</translation>
    </message>
    <message>
        <source>Lane width</source>
        <translation>Lane width</translation>
    </message>
    <message>
        <source>GB 7258 preset</source>
        <translation>GB 7258 preset</translation>
    </message>
    <message>
        <source>Brake system</source>
        <translation>Brake system</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Operator</translation>
    </message>
    <message>
        <source>None (no verdict)</source>
        <translation>None (no verdict)</translation>
    </message>
    <message>
        <source>As the preset</source>
        <translation>As the preset</translation>
    </message>
    <message>
        <source>%1 (t_r ≤ %2 s)</source>
        <translation>%1 (t_r ≤ %2 s)</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>not given</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source> °C</source>
        <translation> °C</translation>
    </message>
    <message>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>as the preset</source>
        <translation>as the preset</translation>
    </message>
    <message>
        <source> km/h</source>
        <translation> km/h</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>e.g. 粤A12345</source>
        <translation>e.g. 粤A12345</translation>
    </message>
    <message>
        <source>17 characters</source>
        <translation>17 characters</translation>
    </message>
    <message>
        <source>0 to 40 °C</source>
        <translation>0 to 40 °C</translation>
    </message>
    <message>
        <source>at most 3 m/s</source>
        <translation>at most 3 m/s</translation>
    </message>
    <message>
        <source>at most 95 %</source>
        <translation>at most 95 %</translation>
    </message>
    <message>
        <source>GB/T 44415-2024 %1: %2</source>
        <translation>GB/T 44415-2024 %1: %2</translation>
    </message>
    <message>
        <source>%1 outside GB/T 44415-2024 %2 (%3)</source>
        <translation>%1 outside GB/T 44415-2024 %2 (%3)</translation>
    </message>
    <message>
        <source>Main antenna ahead of the centre</source>
        <translation>Main antenna ahead of the centre</translation>
    </message>
    <message>
        <source>Main antenna left of the centre</source>
        <translation>Main antenna left of the centre</translation>
    </message>
    <message>
        <source>Transverse slope of the road</source>
        <translation>Transverse slope of the road</translation>
    </message>
    <message>
        <source>From the site survey: one antenna cannot measure it (GB/T 44415-2024 5.2.2: at most 2.0 %)</source>
        <translation>From the site survey: one antenna cannot measure it (GB/T 44415-2024 5.2.2: at most 2.0 %)</translation>
    </message>
    <message>
        <source>GB/T 44415-2024 6.2.3 puts the main antenna at the vehicle centre; on a truck or bus it often sits on the cab. Give its position and the positions are converted to the centre.</source>
        <translation>GB/T 44415-2024 6.2.3 puts the main antenna at the vehicle centre; on a truck or bus it often sits on the cab. Give its position and the positions are converted to the centre.</translation>
    </message>
    <message>
        <source>at most 2.0 %</source>
        <translation>at most 2.0 %</translation>
    </message>
    <message>
        <source> m/s²</source>
        <translation> m/s²</translation>
    </message>
    <message>
        <source>Start of the run</source>
        <translation>Start of the run</translation>
    </message>
    <message>
        <source>Trigger threshold</source>
        <translation>Trigger threshold</translation>
    </message>
    <message>
        <source>Brake pedal switch (event input)</source>
        <translation>Brake pedal switch (event input)</translation>
    </message>
    <message>
        <source>Channel of the log above</source>
        <translation>Channel of the log above</translation>
    </message>
    <message>
        <source>Deceleration above</source>
        <translation>Deceleration above</translation>
    </message>
    <message>
        <source>GB/T 44415-2024 5.4.2.4 wants the brake pedal switch on the receiver&apos;s event input. A log without it can be evaluated from a channel it logged (e.g. brake pressure) or from the deceleration crossing a threshold; such runs are listed as a deviation and never conform.</source>
        <translation>GB/T 44415-2024 5.4.2.4 wants the brake pedal switch on the receiver&apos;s event input. A log without it can be evaluated from a channel it logged (e.g. brake pressure) or from the deceleration crossing a threshold; such runs are listed as a deviation and never conform.</translation>
    </message>
    <message>
        <source>Vehicle and conditions</source>
        <translation>Vehicle and conditions</translation>
    </message>
    <message>
        <source>Preparation</source>
        <translation>Preparation</translation>
    </message>
    <message>
        <source>The preparation of GB/T 44415-2024 clause 6 and the site of 5.2.1 and 5.2.3, answered once per test</source>
        <translation>The preparation of GB/T 44415-2024 clause 6 and the site of 5.2.1 and 5.2.3, answered once per test</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::InstrumentDialog</name>
    <message>
        <source>New instrument</source>
        <translation>New instrument</translation>
    </message>
    <message>
        <source>Instrument %1</source>
        <translation>Instrument %1</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>not given</translation>
    </message>
    <message>
        <source>Identification</source>
        <translation>Identification</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Role</translation>
    </message>
    <message>
        <source>Vendor</source>
        <translation>Vendor</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Model</translation>
    </message>
    <message>
        <source>Serial number</source>
        <translation>Serial number</translation>
    </message>
    <message>
        <source>Firmware</source>
        <translation>Firmware</translation>
    </message>
    <message>
        <source>Constellations</source>
        <translation>Constellations</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>e.g. GPS, BDS</source>
        <translation>e.g. GPS, BDS</translation>
    </message>
    <message>
        <source>Frequencies</source>
        <translation>Frequencies</translation>
    </message>
    <message>
        <source>e.g. L1, L5, B1I, B3I</source>
        <translation>e.g. L1, L5, B1I, B3I</translation>
    </message>
    <message>
        <source>GB/T 44415-2024 5.4.1.1: a multi-frequency receiver using BeiDou (BDS).</source>
        <translation>GB/T 44415-2024 5.4.1.1: a multi-frequency receiver using BeiDou (BDS).</translation>
    </message>
    <message>
        <source>Calibration certificate</source>
        <translation>Calibration certificate</translation>
    </message>
    <message>
        <source>Certificate number</source>
        <translation>Certificate number</translation>
    </message>
    <message>
        <source>Calibration laboratory</source>
        <translation>Calibration laboratory</translation>
    </message>
    <message>
        <source>Calibrated on</source>
        <translation>Calibrated on</translation>
    </message>
    <message>
        <source>Valid until</source>
        <translation>Valid until</translation>
    </message>
    <message>
        <source>Maximum permissible errors (certificate)</source>
        <translation>Maximum permissible errors (certificate)</translation>
    </message>
    <message>
        <source>Time (PPS against UTC)</source>
        <translation>Time (PPS against UTC)</translation>
    </message>
    <message>
        <source> µs</source>
        <translation> µs</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Speed</translation>
    </message>
    <message>
        <source> km/h</source>
        <translation> km/h</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Heading</source>
        <translation>Heading</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Force (force meter)</source>
        <translation>Force (force meter)</translation>
    </message>
    <message>
        <source> N</source>
        <translation> N</translation>
    </message>
    <message>
        <source>GB/T 44415-2024 Table 1: time ±1 µs, speed ±0.25 km/h, position ±25 mm, heading ±0.3°; 5.4.2.3: a force meter within ±5 N.</source>
        <translation>GB/T 44415-2024 Table 1: time ±1 µs, speed ±0.25 km/h, position ±25 mm, heading ±0.3°; 5.4.2.3: a force meter within ±5 N.</translation>
    </message>
    <message>
        <source>Pedal device (GB/T 44415-2024 5.4.2)</source>
        <translation>Pedal device (GB/T 44415-2024 5.4.2)</translation>
    </message>
    <message>
        <source>Trigger force</source>
        <translation>Trigger force</translation>
    </message>
    <message>
        <source>Switch delay</source>
        <translation>Switch delay</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>5.4.2.2: the switch fires before the pedal force reaches 10 N; 5.4.2.3: its delay is at most 5 ms.</source>
        <translation>5.4.2.2: the switch fires before the pedal force reaches 10 N; 5.4.2.3: its delay is at most 5 ms.</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>Other</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notes</translation>
    </message>
    <message>
        <source>Retired on</source>
        <translation>Retired on</translation>
    </message>
    <message>
        <source>in service</source>
        <translation>in service</translation>
    </message>
    <message>
        <source>Give the serial number: the logs and the record name the instrument by it.</source>
        <translation>Give the serial number: the logs and the record name the instrument by it.</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::InstrumentLabels</name>
    <message>
        <source>Receiver</source>
        <translation>Receiver</translation>
    </message>
    <message>
        <source>Pedal switch</source>
        <translation>Pedal switch</translation>
    </message>
    <message>
        <source>Pedal force meter</source>
        <translation>Pedal force meter</translation>
    </message>
    <message>
        <source>Base station</source>
        <translation>Base station</translation>
    </message>
    <message>
        <source>valid</source>
        <translation>valid</translation>
    </message>
    <message>
        <source>expires soon</source>
        <translation>expires soon</translation>
    </message>
    <message>
        <source>expired</source>
        <translation>expired</translation>
    </message>
    <message>
        <source>no certificate</source>
        <translation>no certificate</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::InstrumentsPage</name>
    <message>
        <source>The station&apos;s instruments and their calibration certificates (ISO/IEC 17025 6.4). Every log is evaluated with them: the receiver the log names (or the only one), the pedal device and the base station. A run measured with an instrument whose certificate has expired or is missing is not judged; the certified errors are the inputs of the uncertainty budget.</source>
        <translation>The station&apos;s instruments and their calibration certificates (ISO/IEC 17025 6.4). Every log is evaluated with them: the receiver the log names (or the only one), the pedal device and the base station. A run measured with an instrument whose certificate has expired or is missing is not judged; the certified errors are the inputs of the uncertainty budget.</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Role</translation>
    </message>
    <message>
        <source>Vendor and model</source>
        <translation>Vendor and model</translation>
    </message>
    <message>
        <source>Serial number</source>
        <translation>Serial number</translation>
    </message>
    <message>
        <source>Certificate</source>
        <translation>Certificate</translation>
    </message>
    <message>
        <source>Laboratory</source>
        <translation>Laboratory</translation>
    </message>
    <message>
        <source>Calibrated</source>
        <translation>Calibrated</translation>
    </message>
    <message>
        <source>Valid until</source>
        <translation>Valid until</translation>
    </message>
    <message>
        <source>Status today</source>
        <translation>Status today</translation>
    </message>
    <message>
        <source>Add…</source>
        <translation>Add…</translation>
    </message>
    <message>
        <source>Edit…</source>
        <translation>Edit…</translation>
    </message>
    <message>
        <source>Retire…</source>
        <translation>Retire…</translation>
    </message>
    <message>
        <source>Import register…</source>
        <translation>Import register…</translation>
    </message>
    <message>
        <source>Export register…</source>
        <translation>Export register…</translation>
    </message>
    <message>
        <source>A retired instrument stays in the register, greyed, and is no longer chosen for a run (ISO/IEC 17025 6.4.13: the records of the tests it measured still name it).</source>
        <translation>A retired instrument stays in the register, greyed, and is no longer chosen for a run (ISO/IEC 17025 6.4.13: the records of the tests it measured still name it).</translation>
    </message>
    <message>
        <source>The register kept in the settings cannot be read (%1); it is kept as it is until another is imported or an instrument added.</source>
        <translation>The register kept in the settings cannot be read (%1); it is kept as it is until another is imported or an instrument added.</translation>
    </message>
    <message>
        <source>retired on %1</source>
        <translation>retired on %1</translation>
    </message>
    <message>
        <source>Valid for %1 more days (until %2)</source>
        <translation>Valid for %1 more days (until %2)</translation>
    </message>
    <message>
        <source>Calibrated only on %1</source>
        <translation>Calibrated only on %1</translation>
    </message>
    <message>
        <source>Expired on %1</source>
        <translation>Expired on %1</translation>
    </message>
    <message>
        <source>No certificate number or no date of validity: runs measured with it are not judged.</source>
        <translation>No certificate number or no date of validity: runs measured with it are not judged.</translation>
    </message>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>%1 cannot be read: %2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1 cannot be written: %2</source>
        <translation>%1 cannot be written: %2</translation>
    </message>
    <message>
        <source>Retire an instrument</source>
        <translation>Retire an instrument</translation>
    </message>
    <message>
        <source>%1 %2 (serial number %3) is retired on the day below. It stays in the register, greyed, and is no longer chosen for a run.</source>
        <translation>%1 %2 (serial number %3) is retired on the day below. It stays in the register, greyed, and is no longer chosen for a run.</translation>
    </message>
    <message>
        <source>Retired on</source>
        <translation>Retired on</translation>
    </message>
    <message>
        <source>Import instrument register</source>
        <translation>Import instrument register</translation>
    </message>
    <message>
        <source>Instrument registers (*.json)</source>
        <translation>Instrument registers (*.json)</translation>
    </message>
    <message>
        <source>Replace the %1 instruments of the register by those of %2?</source>
        <translation>Replace the %1 instruments of the register by those of %2?</translation>
    </message>
    <message>
        <source>Export instrument register</source>
        <translation>Export instrument register</translation>
    </message>
    <message>
        <source>Changes made while the archive could not be reached are saved there at the next chance.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The register of the station archive %1. What you change here is saved there when you press OK, as a new version of each instrument changed; earlier versions are kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The register of the station server %1. Only a supervisor changes it (ISO/IEC 17025 6.4): you can look at it and export it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The station archive %1 holds no register yet: the one below is saved there when you press OK.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The station archive %1 could not be read (%2). This is the copy kept on this computer; what you change is saved to the archive as soon as it can be reached.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>brakelab::ui::Labels</name>
    <message>
        <source>Pedal event inside the data</source>
        <translation>Pedal event inside the data</translation>
    </message>
    <message>
        <source>Data update rate</source>
        <translation>Data update rate</translation>
    </message>
    <message>
        <source>RTK fixed solution</source>
        <translation>RTK fixed solution</translation>
    </message>
    <message>
        <source>No gap in the recording</source>
        <translation>No gap in the recording</translation>
    </message>
    <message>
        <source>Longitudinal acceleration before the pedal</source>
        <translation>Longitudinal acceleration before the pedal</translation>
    </message>
    <message>
        <source>Yaw rate before the pedal</source>
        <translation>Yaw rate before the pedal</translation>
    </message>
    <message>
        <source>Steady speed before the pedal</source>
        <translation>Steady speed before the pedal</translation>
    </message>
    <message>
        <source>Vehicle came to a stop</source>
        <translation>Vehicle came to a stop</translation>
    </message>
    <message>
        <source>Ambient temperature</source>
        <translation>Ambient temperature</translation>
    </message>
    <message>
        <source>Wind speed</source>
        <translation>Wind speed</translation>
    </message>
    <message>
        <source>Relative humidity</source>
        <translation>Relative humidity</translation>
    </message>
    <message>
        <source>Braking performance (distance or MFDD)</source>
        <translation>Braking performance (distance or MFDD)</translation>
    </message>
    <message>
        <source>Corrected braking distance</source>
        <translation>Corrected braking distance</translation>
    </message>
    <message>
        <source>Mean fully developed deceleration</source>
        <translation>Mean fully developed deceleration</translation>
    </message>
    <message>
        <source>Within the lane</source>
        <translation>Within the lane</translation>
    </message>
    <message>
        <source>Brake coordination time</source>
        <translation>Brake coordination time</translation>
    </message>
    <message>
        <source>Pass</source>
        <translation>Pass</translation>
    </message>
    <message>
        <source>Fail</source>
        <translation>Fail</translation>
    </message>
    <message>
        <source>Not evaluable</source>
        <translation>Not evaluable</translation>
    </message>
    <message>
        <source>Invalid</source>
        <translation>Invalid</translation>
    </message>
    <message>
        <source>Not judged</source>
        <translation>Not judged</translation>
    </message>
    <message>
        <source>The file could not be read.</source>
        <translation>The file could not be read.</translation>
    </message>
    <message>
        <source>The file is not a log BrakeLab can read, or it is damaged.</source>
        <translation>The file is not a log BrakeLab can read, or it is damaged.</translation>
    </message>
    <message>
        <source>The file holds no usable GNSS epoch.</source>
        <translation>The file holds no usable GNSS epoch.</translation>
    </message>
    <message>
        <source>The file could not be read with these settings.</source>
        <translation>The file could not be read with these settings.</translation>
    </message>
    <message>
        <source>No braking run could be evaluated in this file.</source>
        <translation>No braking run could be evaluated in this file.</translation>
    </message>
    <message>
        <source>Manual</source>
        <translation>Manual</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Automatic</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>Other</translation>
    </message>
    <message>
        <source>Not given</source>
        <translation>Not given</translation>
    </message>
    <message>
        <source>Hydraulic</source>
        <translation>Hydraulic</translation>
    </message>
    <message>
        <source>Air</source>
        <translation>Air</translation>
    </message>
    <message>
        <source>Articulated vehicle / road train</source>
        <translation>Articulated vehicle / road train</translation>
    </message>
    <message>
        <source>unladen</source>
        <translation>unladen</translation>
    </message>
    <message>
        <source>laden</source>
        <translation>laden</translation>
    </message>
    <message>
        <source>any load</source>
        <translation>any load</translation>
    </message>
    <message>
        <source>%1, %2 (%3 km/h)</source>
        <translation>%1, %2 (%3 km/h)</translation>
    </message>
    <message>
        <source> [unconfirmed]</source>
        <translation> [unconfirmed]</translation>
    </message>
    <message>
        <source>ISO 15037-2 zero-phase low-pass</source>
        <translation>ISO 15037-2 zero-phase low-pass</translation>
    </message>
    <message>
        <source>None (values as recorded)</source>
        <translation>None (values as recorded)</translation>
    </message>
    <message>
        <source>Dual antenna</source>
        <translation>Dual antenna</translation>
    </message>
    <message>
        <source>Course over ground (approximate)</source>
        <translation>Course over ground (approximate)</translation>
    </message>
    <message>
        <source>None</source>
        <translation>None</translation>
    </message>
    <message>
        <source>75 % of the prescribed MFDD</source>
        <translation>75 % of the prescribed MFDD</translation>
    </message>
    <message>
        <source>75 % of the measured MFDD</source>
        <translation>75 % of the measured MFDD</translation>
    </message>
    <message>
        <source>Loading was cancelled.</source>
        <translation>Loading was cancelled.</translation>
    </message>
    <message>
        <source>%1 UTC (GPS week %2, %3 s)</source>
        <translation>%1 UTC (GPS week %2, %3 s)</translation>
    </message>
    <message>
        <source>Pedal event at %1 lies after the last epoch (%2).</source>
        <translation>Pedal event at %1 lies after the last epoch (%2).</translation>
    </message>
    <message>
        <source>Pedal event at %1 lies before the first usable epoch (%2).</source>
        <translation>Pedal event at %1 lies before the first usable epoch (%2).</translation>
    </message>
    <message>
        <source>Pedal event at %1 falls into a gap in the epochs.</source>
        <translation>Pedal event at %1 falls into a gap in the epochs.</translation>
    </message>
    <message>
        <source>The vehicle did not stop: the speed never fell below %1 after the pedal event (7.2.2).</source>
        <translation>The vehicle did not stop: the speed never fell below %1 after the pedal event (7.2.2).</translation>
    </message>
    <message>
        <source>Mean fully developed deceleration not evaluable: the speed never fell below 0.1 v_a0 (7.3).</source>
        <translation>Mean fully developed deceleration not evaluable: the speed never fell below 0.1 v_a0 (7.3).</translation>
    </message>
    <message>
        <source>The deceleration never reached 75 % of the prescribed MFDD (%1); the brake coordination time refers to the measured MFDD (7.4).</source>
        <translation>The deceleration never reached 75 % of the prescribed MFDD (%1); the brake coordination time refers to the measured MFDD (7.4).</translation>
    </message>
    <message>
        <source>Brake coordination time t_r not evaluable (7.4).</source>
        <translation>Brake coordination time t_r not evaluable (7.4).</translation>
    </message>
    <message>
        <source>No nominal braking speed given: corrected braking distance not evaluable (7.5).</source>
        <translation>No nominal braking speed given: corrected braking distance not evaluable (7.5).</translation>
    </message>
    <message>
        <source>Heading from course over ground: the heading at the stop is taken at the last epoch above %1; the yaw angle is approximate (7.6).</source>
        <translation>Heading from course over ground: the heading at the stop is taken at the last epoch above %1; the yaw angle is approximate (7.6).</translation>
    </message>
    <message>
        <source>No heading at the pedal or at the stop: yaw angle not evaluable (7.6).</source>
        <translation>No heading at the pedal or at the stop: yaw angle not evaluable (7.6).</translation>
    </message>
    <message>
        <source>Fewer than two epochs before the pedal: no braking baseline (7.7.1).</source>
        <translation>Fewer than two epochs before the pedal: no braking baseline (7.7.1).</translation>
    </message>
    <message>
        <source>Lane width, vehicle length or vehicle width not given: lane departure not evaluable (7.7.2).</source>
        <translation>Lane width, vehicle length or vehicle width not given: lane departure not evaluable (7.7.2).</translation>
    </message>
    <message>
        <source>Data update rate %1 is below %2.</source>
        <translation>Data update rate %1 is below %2.</translation>
    </message>
    <message>
        <source>%1 of %2 epochs of the run are not RTK fixed.</source>
        <translation>%1 of %2 epochs of the run are not RTK fixed.</translation>
    </message>
    <message>
        <source>The recording has a gap of %1.</source>
        <translation>The recording has a gap of %1.</translation>
    </message>
    <message>
        <source>Only %1 recorded before the pedal event, %2 required.</source>
        <translation>Only %1 recorded before the pedal event, %2 required.</translation>
    </message>
    <message>
        <source>Mean longitudinal acceleration before the pedal exceeds %1.</source>
        <translation>Mean longitudinal acceleration before the pedal exceeds %1.</translation>
    </message>
    <message>
        <source>Mean yaw rate before the pedal exceeds %1.</source>
        <translation>Mean yaw rate before the pedal exceeds %1.</translation>
    </message>
    <message>
        <source>No heading before the pedal.</source>
        <translation>No heading before the pedal.</translation>
    </message>
    <message>
        <source>Speed before the pedal varies by more than ±%1.</source>
        <translation>Speed before the pedal varies by more than ±%1.</translation>
    </message>
    <message>
        <source>No data before the pedal.</source>
        <translation>No data before the pedal.</translation>
    </message>
    <message>
        <source>The vehicle did not come to a stop.</source>
        <translation>The vehicle did not come to a stop.</translation>
    </message>
    <message>
        <source>Braking distance or MFDD: one of the two suffices (GB 7258-2017 7.10.2).</source>
        <translation>Braking distance or MFDD: one of the two suffices (GB 7258-2017 7.10.2).</translation>
    </message>
    <message>
        <source>Line %1: %2</source>
        <translation>Line %1: %2</translation>
    </message>
    <message>
        <source>Byte offset %1: %2</source>
        <translation>Byte offset %1: %2</translation>
    </message>
    <message>
        <source>Transverse slope of the test road</source>
        <translation>Transverse slope of the test road</translation>
    </message>
    <message>
        <source>Longitudinal grade over any 50 m</source>
        <translation>Longitudinal grade over any 50 m</translation>
    </message>
    <message>
        <source>Yaw rate steadiness before the pedal</source>
        <translation>Yaw rate steadiness before the pedal</translation>
    </message>
    <message>
        <source>Mean speed of the two halves before the pedal</source>
        <translation>Mean speed of the two halves before the pedal</translation>
    </message>
    <message>
        <source>The longitudinal grade of the %1 recorded exceeds %2 (5.2.2).</source>
        <translation>The longitudinal grade of the %1 recorded exceeds %2 (5.2.2).</translation>
    </message>
    <message>
        <source>The longitudinal grade over 50 m exceeds %1 (5.2.2).</source>
        <translation>The longitudinal grade over 50 m exceeds %1 (5.2.2).</translation>
    </message>
    <message>
        <source>Only %1 of track recorded: the grade is judged over that length instead of %2.</source>
        <translation>Only %1 of track recorded: the grade is judged over that length instead of %2.</translation>
    </message>
    <message>
        <source>The vehicle hardly moved: there is no track to judge the grade on.</source>
        <translation>The vehicle hardly moved: there is no track to judge the grade on.</translation>
    </message>
    <message>
        <source>The yaw rate before the pedal fluctuates: its standard deviation exceeds %1 (ISO 15037-2 6.2.2).</source>
        <translation>The yaw rate before the pedal fluctuates: its standard deviation exceeds %1 (ISO 15037-2 6.2.2).</translation>
    </message>
    <message>
        <source>The mean speeds of the first and second half of the steady driving differ by more than %1 (ISO 15037-2 6.2.2).</source>
        <translation>The mean speeds of the first and second half of the steady driving differ by more than %1 (ISO 15037-2 6.2.2).</translation>
    </message>
    <message>
        <source>Evaluated without the zero-phase filter of ISO 15037-2 4.3.5 (values as recorded).</source>
        <translation>Evaluated without the zero-phase filter of ISO 15037-2 4.3.5 (values as recorded).</translation>
    </message>
    <message>
        <source>Heading from course over ground instead of a dual antenna: the yaw angle is approximate.</source>
        <translation>Heading from course over ground instead of a dual antenna: the yaw angle is approximate.</translation>
    </message>
    <message>
        <source>Main antenna %1 ahead of and %2 left of the vehicle centre, not at the centre (GB/T 44415-2024 6.2.3); the positions were converted to the centre.</source>
        <translation>Main antenna %1 ahead of and %2 left of the vehicle centre, not at the centre (GB/T 44415-2024 6.2.3); the positions were converted to the centre.</translation>
    </message>
    <message>
        <source>Where no heading was recorded the antenna position could not be converted to the vehicle centre.</source>
        <translation>Where no heading was recorded the antenna position could not be converted to the vehicle centre.</translation>
    </message>
    <message>
        <source>The GB 7258-2017 limit row used is not confirmed against a primary copy of the standard.</source>
        <translation>The GB 7258-2017 limit row used is not confirmed against a primary copy of the standard.</translation>
    </message>
    <message>
        <source>No environment data recorded: temperature, wind, humidity and transverse slope (5.1, 5.2.2).</source>
        <translation>No environment data recorded: temperature, wind, humidity and transverse slope (5.1, 5.2.2).</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>failed</translation>
    </message>
    <message>
        <source>%1: not met</source>
        <translation>%1: not met</translation>
    </message>
    <message>
        <source>%1 not met: %2</source>
        <translation>%1 not met: %2</translation>
    </message>
    <message>
        <source>%1 not evaluable: %2</source>
        <translation>%1 not evaluable: %2</translation>
    </message>
    <message>
        <source>%1 not recorded (GB/T 44415-2024 5.1, 5.2.2).</source>
        <translation>%1 not recorded (GB/T 44415-2024 5.1, 5.2.2).</translation>
    </message>
    <message>
        <source>%1 not met: %2, limit %3</source>
        <translation>%1 not met: %2, limit %3</translation>
    </message>
    <message>
        <source>Conditional pass</source>
        <translation>Conditional pass</translation>
    </message>
    <message>
        <source>Conditional fail</source>
        <translation>Conditional fail</translation>
    </message>
    <message>
        <source>Receiver position noise</source>
        <translation>Receiver position noise</translation>
    </message>
    <message>
        <source>Receiver height noise</source>
        <translation>Receiver height noise</translation>
    </message>
    <message>
        <source>Receiver speed noise</source>
        <translation>Receiver speed noise</translation>
    </message>
    <message>
        <source>Receiver heading noise</source>
        <translation>Receiver heading noise</translation>
    </message>
    <message>
        <source>Pedal switch delay (5.4.2.3)</source>
        <translation>Pedal switch delay (5.4.2.3)</translation>
    </message>
    <message>
        <source>Speed MPE (Table 1)</source>
        <translation>Speed MPE (Table 1)</translation>
    </message>
    <message>
        <source>Position MPE (Table 1)</source>
        <translation>Position MPE (Table 1)</translation>
    </message>
    <message>
        <source>Heading MPE (Table 1)</source>
        <translation>Heading MPE (Table 1)</translation>
    </message>
    <message>
        <source>Time MPE (Table 1)</source>
        <translation>Time MPE (Table 1)</translation>
    </message>
    <message>
        <source>Processing (filter, interpolation)</source>
        <translation>Processing (filter, interpolation)</translation>
    </message>
    <message>
        <source>Epoch discretisation</source>
        <translation>Epoch discretisation</translation>
    </message>
    <message>
        <source>law of propagation (GUM, JJF 1059.1-2012)</source>
        <translation>law of propagation (GUM, JJF 1059.1-2012)</translation>
    </message>
    <message>
        <source>Monte Carlo (JJF 1059.2-2012)</source>
        <translation>Monte Carlo (JJF 1059.2-2012)</translation>
    </message>
    <message>
        <source>not evaluated</source>
        <translation>not evaluated</translation>
    </message>
    <message>
        <source>guard band w = U (ILAC-G8:09/2019 4.2.2)</source>
        <translation>guard band w = U (ILAC-G8:09/2019 4.2.2)</translation>
    </message>
    <message>
        <source>simple acceptance, shared risk (ILAC-G8:09/2019 4.2.1)</source>
        <translation>simple acceptance, shared risk (ILAC-G8:09/2019 4.2.1)</translation>
    </message>
    <message>
        <source>%1 not evaluable</source>
        <translation>%1 not evaluable</translation>
    </message>
    <message>
        <source>Pedal event outside the recorded data</source>
        <translation>Pedal event outside the recorded data</translation>
    </message>
    <message>
        <source>Did not stop (lowest speed %1)</source>
        <translation>Did not stop (lowest speed %1)</translation>
    </message>
    <message>
        <source>Gap of %1 in the recording (limit %2)</source>
        <translation>Gap of %1 in the recording (limit %2)</translation>
    </message>
    <message>
        <source>Speed before the pedal varies by %1 (limit %2)</source>
        <translation>Speed before the pedal varies by %1 (limit %2)</translation>
    </message>
    <message>
        <source>Mean speeds of the two halves before the pedal differ by %1 (limit %2)</source>
        <translation>Mean speeds of the two halves before the pedal differ by %1 (limit %2)</translation>
    </message>
    <message>
        <source>%1 %2 (required %3)</source>
        <translation>%1 %2 (required %3)</translation>
    </message>
    <message>
        <source>%1 %2 (limit %3)</source>
        <translation>%1 %2 (limit %3)</translation>
    </message>
    <message>
        <source>Leaves the lane by %1</source>
        <translation>Leaves the lane by %1</translation>
    </message>
    <message>
        <source>Brake coordination time %1 (limit %2)</source>
        <translation>Brake coordination time %1 (limit %2)</translation>
    </message>
    <message>
        <source>Braking: S_norm %1 (limit %2), MFDD %3 (limit %4)</source>
        <translation>Braking: S_norm %1 (limit %2), MFDD %3 (limit %4)</translation>
    </message>
    <message>
        <source>, </source>
        <extracomment>separator of a list (&quot;3 NMEA messages, 1 UBX message&quot;)</extracomment>
        <translation>, </translation>
    </message>
    <message numerus="yes">
        <source>%n %1 message(s)</source>
        <translation>
            <numerusform>%n %1 message</numerusform>
            <numerusform>%n %1 messages</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n message(s) rejected</source>
        <translation>
            <numerusform>%n message rejected</numerusform>
            <numerusform>%n messages rejected</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n byte(s) unrecognised</source>
        <translation>
            <numerusform>%n byte unrecognised</numerusform>
            <numerusform>%n bytes unrecognised</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n message(s) of a protocol this version does not decode</source>
        <translation>
            <numerusform>%n message of a protocol this version does not decode</numerusform>
            <numerusform>%n messages of a protocol this version does not decode</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n message(s) of other protocols ignored (format %1)</source>
        <translation>
            <numerusform>%n message of other protocols ignored (format %1)</numerusform>
            <numerusform>%n messages of other protocols ignored (format %1)</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: %2; %3</source>
        <extracomment>what a receiver log held: &quot;5000 bytes: 3 NMEA messages; 1 message rejected, 4 bytes unrecognised&quot;</extracomment>
        <translation>%1: %2; %3</translation>
    </message>
    <message numerus="yes">
        <source>%n byte(s)</source>
        <translation>
            <numerusform>%n byte</numerusform>
            <numerusform>%n bytes</numerusform>
        </translation>
    </message>
    <message>
        <source>no receiver message</source>
        <translation>no receiver message</translation>
    </message>
    <message>
        <source>The file cannot be opened.</source>
        <translation>The file cannot be opened.</translation>
    </message>
    <message>
        <source>The file does not exist: it was moved, renamed or deleted.</source>
        <translation>The file does not exist: it was moved, renamed or deleted.</translation>
    </message>
    <message>
        <source>This user may not read the file: check its permissions.</source>
        <translation>This user may not read the file: check its permissions.</translation>
    </message>
    <message>
        <source>The file could not be read to its end: the disk or the network drive may have failed.</source>
        <translation>The file could not be read to its end: the disk or the network drive may have failed.</translation>
    </message>
    <message>
        <source>The file is empty (0 bytes).</source>
        <translation>The file is empty (0 bytes).</translation>
    </message>
    <message>
        <source>The run CSV is of version %1; this version of BrakeLab reads version 1.</source>
        <translation>The run CSV is of version %1; this version of BrakeLab reads version 1.</translation>
    </message>
    <message>
        <source>The pedal event line has no valid time: &apos;%1&apos;.</source>
        <translation>The pedal event line has no valid time: &apos;%1&apos;.</translation>
    </message>
    <message>
        <source>The origin line needs latitude, longitude and height: &apos;%1&apos;.</source>
        <translation>The origin line needs latitude, longitude and height: &apos;%1&apos;.</translation>
    </message>
    <message>
        <source>Not a BrakeLab run CSV: its first line must be &apos;# brakelab-run 1&apos;.</source>
        <translation>Not a BrakeLab run CSV: its first line must be &apos;# brakelab-run 1&apos;.</translation>
    </message>
    <message>
        <source>The column header lacks the column &apos;%1&apos;.</source>
        <translation>The column header lacks the column &apos;%1&apos;.</translation>
    </message>
    <message>
        <source>The time goes backwards: %1 s after %2 s (line %3).</source>
        <translation>The time goes backwards: %1 s after %2 s (line %3).</translation>
    </message>
    <message>
        <source>The run CSV has no column header line: the file is cut short.</source>
        <translation>The run CSV has no column header line: the file is cut short.</translation>
    </message>
    <message>
        <source>The file holds only blank lines.</source>
        <translation>The file holds only blank lines.</translation>
    </message>
    <message>
        <source>The run CSV holds no valid data row: the file is cut short or damaged.</source>
        <translation>The run CSV holds no valid data row: the file is cut short or damaged.</translation>
    </message>
    <message>
        <source>No receiver message BrakeLab can decode was found (%1).</source>
        <translation>No receiver message BrakeLab can decode was found (%1).</translation>
    </message>
    <message>
        <source>No epoch with a position or speed was decoded (%1 epochs; %2).</source>
        <translation>No epoch with a position or speed was decoded (%1 epochs; %2).</translation>
    </message>
    <message>
        <source>Not a VBO file: no [data] section in its %1 lines.</source>
        <translation>Not a VBO file: no [data] section in its %1 lines.</translation>
    </message>
    <message>
        <source>The VBO file has no readable data row (%1 rows rejected).</source>
        <translation>The VBO file has no readable data row (%1 rows rejected).</translation>
    </message>
    <message>
        <source>The log holds fewer than two epochs with a time.</source>
        <translation>The log holds fewer than two epochs with a time.</translation>
    </message>
    <message>
        <source>The log holds fewer than two epochs with time, position and speed.</source>
        <translation>The log holds fewer than two epochs with time, position and speed.</translation>
    </message>
    <message>
        <source>The recording folder %1 cannot be created.</source>
        <translation>The recording folder %1 cannot be created.</translation>
    </message>
    <message>
        <source>%1 holds a recording that was not closed cleanly: recover it, or record into another folder.</source>
        <translation>%1 holds a recording that was not closed cleanly: recover it, or record into another folder.</translation>
    </message>
    <message>
        <source>%1 already holds a recording: record into another folder.</source>
        <translation>%1 already holds a recording: record into another folder.</translation>
    </message>
    <message>
        <source>The journal file %1 cannot be created: check that the folder can be written and the disk is not full.</source>
        <translation>The journal file %1 cannot be created: check that the folder can be written and the disk is not full.</translation>
    </message>
    <message>
        <source>%1 cannot be written.</source>
        <translation>%1 cannot be written.</translation>
    </message>
    <message>
        <source>The received bytes could not be written to the journal: check that the disk is not full.</source>
        <translation>The received bytes could not be written to the journal: check that the disk is not full.</translation>
    </message>
    <message>
        <source>%1 UTC</source>
        <comment>a UTC date and time of day, or a time of day</comment>
        <translation>%1 UTC</translation>
    </message>
    <message>
        <source> or </source>
        <translation> or </translation>
    </message>
    <message>
        <source>The file is not valid JSON: it is damaged or cut short.</source>
        <translation>The file is not valid JSON: it is damaged or cut short.</translation>
    </message>
    <message>
        <source>The file holds JSON, but no BrakeLab session.</source>
        <translation>The file holds JSON, but no BrakeLab session.</translation>
    </message>
    <message>
        <source>The file is not a BrakeLab session: it lacks the mark of a session file.</source>
        <translation>The file is not a BrakeLab session: it lacks the mark of a session file.</translation>
    </message>
    <message>
        <source>The session file is of version %1; this version of BrakeLab reads session files up to version %2.</source>
        <translation>The session file is of version %1; this version of BrakeLab reads session files up to version %2.</translation>
    </message>
    <message>
        <source>%1 is not a date and time (ISO 8601, e.g. 2025-03-14T09:30:00).</source>
        <translation>%1 is not a date and time (ISO 8601, e.g. 2025-03-14T09:30:00).</translation>
    </message>
    <message>
        <source>%1 must be a number or empty.</source>
        <translation>%1 must be a number or empty.</translation>
    </message>
    <message>
        <source>%1 must be a number.</source>
        <translation>%1 must be a number.</translation>
    </message>
    <message>
        <source>%1 must be a whole number, 0 or more.</source>
        <translation>%1 must be a whole number, 0 or more.</translation>
    </message>
    <message>
        <source>%1 must be yes or no (true or false).</source>
        <translation>%1 must be yes or no (true or false).</translation>
    </message>
    <message>
        <source>%1 must be text.</source>
        <translation>%1 must be text.</translation>
    </message>
    <message>
        <source>%1 must be a group of values ({…}).</source>
        <translation>%1 must be a group of values ({…}).</translation>
    </message>
    <message>
        <source>%1 must be a group of values ({…}) or empty.</source>
        <translation>%1 must be a group of values ({…}) or empty.</translation>
    </message>
    <message>
        <source>%1 must be a list ([…]).</source>
        <translation>%1 must be a list ([…]).</translation>
    </message>
    <message>
        <source>%1 must be one of: %2.</source>
        <translation>%1 must be one of: %2.</translation>
    </message>
    <message>
        <source>%1 holds the unknown key &apos;%2&apos;.</source>
        <translation>%1 holds the unknown key &apos;%2&apos;.</translation>
    </message>
    <message>
        <source>%1 lists more than %2 axles.</source>
        <translation>%1 lists more than %2 axles.</translation>
    </message>
    <message>
        <source>%1 needs a valid latitude, longitude and height of the base station.</source>
        <translation>%1 needs a valid latitude, longitude and height of the base station.</translation>
    </message>
    <message>
        <source>%1 is not a valid measurement uncertainty budget.</source>
        <translation>%1 is not a valid measurement uncertainty budget.</translation>
    </message>
    <message>
        <source>Log file %1 of the session is of an unknown format.</source>
        <translation>Log file %1 of the session is of an unknown format.</translation>
    </message>
    <message>
        <source>The data embedded for log file %1 of the session are of an unknown encoding.</source>
        <translation>The data embedded for log file %1 of the session are of an unknown encoding.</translation>
    </message>
    <message>
        <source>The data embedded for log file %1 of the session are damaged.</source>
        <translation>The data embedded for log file %1 of the session are damaged.</translation>
    </message>
    <message>
        <source>Log file %1 of the session has no SHA-256.</source>
        <translation>Log file %1 of the session has no SHA-256.</translation>
    </message>
    <message>
        <source>The data embedded for log file %1 of the session do not match their SHA-256: they were changed.</source>
        <translation>The data embedded for log file %1 of the session do not match their SHA-256: they were changed.</translation>
    </message>
    <message>
        <source>Log file %1 of the session has neither embedded data nor a path to its file.</source>
        <translation>Log file %1 of the session has neither embedded data nor a path to its file.</translation>
    </message>
    <message>
        <source>Only an archive server is initialised (postgresql://USER@HOST[:PORT]/DBNAME); a folder archive is created by its first save.</source>
        <translation>Only an archive server is initialised (postgresql://USER@HOST[:PORT]/DBNAME); a folder archive is created by its first save.</translation>
    </message>
    <message>
        <source>Roles are held by an archive server; a folder archive has none.</source>
        <translation>Roles are held by an archive server; a folder archive has none.</translation>
    </message>
    <message>
        <source>Unknown role &apos;%1&apos;: operator, supervisor or auditor.</source>
        <translation>Unknown role &apos;%1&apos;: operator, supervisor or auditor.</translation>
    </message>
    <message>
        <source>The server %1 has no login &apos;%2&apos;: its administrator creates it first.</source>
        <translation>The server %1 has no login &apos;%2&apos;: its administrator creates it first.</translation>
    </message>
    <message>
        <source>The archive server %1 does not let the login %2 do this: it needs the role %3.</source>
        <translation>The archive server %1 does not let the login %2 do this: it needs the role %3.</translation>
    </message>
    <message>
        <source>%1 is a file; an archive is a folder holding %2.</source>
        <translation>%1 is a file; an archive is a folder holding %2.</translation>
    </message>
    <message>
        <source>The archive folder %1 cannot be created.</source>
        <translation>The archive folder %1 cannot be created.</translation>
    </message>
    <message>
        <source>The archive folder %1 is read-only: tests cannot be saved there.</source>
        <translation>The archive folder %1 is read-only: tests cannot be saved there.</translation>
    </message>
    <message>
        <source>There is no archive in %1.</source>
        <translation>There is no archive in %1.</translation>
    </message>
    <message>
        <source>%1 has no valid schema version.</source>
        <translation>%1 has no valid schema version.</translation>
    </message>
    <message>
        <source>%1 is not a BrakeLab archive or is damaged.</source>
        <translation>%1 is not a BrakeLab archive or is damaged.</translation>
    </message>
    <message>
        <source>The archive %1 has schema version %2; this BrakeLab %4 reads up to version %3.</source>
        <translation>The archive %1 has schema version %2; this BrakeLab %4 reads up to version %3.</translation>
    </message>
    <message>
        <source>The database %1 holds no BrakeLab archive yet: its administrator creates it first.</source>
        <translation>The database %1 holds no BrakeLab archive yet: its administrator creates it first.</translation>
    </message>
    <message>
        <source>The archive %1 has schema version %2: its administrator upgrades it to version %3.</source>
        <translation>The archive %1 has schema version %2: its administrator upgrades it to version %3.</translation>
    </message>
    <message>
        <source>%1 holds no archive (opened read-only: none can be created).</source>
        <translation>%1 holds no archive (opened read-only: none can be created).</translation>
    </message>
    <message>
        <source>The archive %1 has schema version %2 and must be upgraded to version %3, which needs write access.</source>
        <translation>The archive %1 has schema version %2 and must be upgraded to version %3, which needs write access.</translation>
    </message>
    <message>
        <source>%1 is a database, but not a BrakeLab archive.</source>
        <translation>%1 is a database, but not a BrakeLab archive.</translation>
    </message>
    <message>
        <source>The file %1 has an unknown role &apos;%2&apos;.</source>
        <translation>The file %1 has an unknown role &apos;%2&apos;.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a file name.</source>
        <translation>&apos;%1&apos; is not a file name.</translation>
    </message>
    <message>
        <source>The file %1 has no SHA-256.</source>
        <translation>The file %1 has no SHA-256.</translation>
    </message>
    <message>
        <source>A test needs at least one log file.</source>
        <translation>A test needs at least one log file.</translation>
    </message>
    <message>
        <source>%1 log files but %2 results.</source>
        <translation>%1 log files but %2 results.</translation>
    </message>
    <message>
        <source>The file %1 cannot be read.</source>
        <translation>The file %1 cannot be read.</translation>
    </message>
    <message>
        <source>The file %1 has %2 bytes, but %3 were declared.</source>
        <translation>The file %1 has %2 bytes, but %3 were declared.</translation>
    </message>
    <message>
        <source>The file %1 changed after it was read: its SHA-256 differs.</source>
        <translation>The file %1 changed after it was read: its SHA-256 differs.</translation>
    </message>
    <message>
        <source>Test %1 holds no printed record.</source>
        <translation>Test %1 holds no printed record.</translation>
    </message>
    <message>
        <source>The archive %1 is open read-only.</source>
        <translation>The archive %1 is open read-only.</translation>
    </message>
    <message>
        <source>The archive has no test %1.</source>
        <translation>The archive has no test %1.</translation>
    </message>
    <message>
        <source>Test %1 was replaced by test %2: amend test %2.</source>
        <translation>Test %1 was replaced by test %2: amend test %2.</translation>
    </message>
    <message>
        <source>Test %1 is void and cannot be amended.</source>
        <translation>Test %1 is void and cannot be amended.</translation>
    </message>
    <message>
        <source>A test is voided with a reason.</source>
        <translation>A test is voided with a reason.</translation>
    </message>
    <message>
        <source>Test %1 was replaced by test %2: void test %2.</source>
        <translation>Test %1 was replaced by test %2: void test %2.</translation>
    </message>
    <message>
        <source>Test %1 was voided on %2 by %3.</source>
        <translation>Test %1 was voided on %2 by %3.</translation>
    </message>
    <message>
        <source>The archived content of test %1 is damaged (not JSON).</source>
        <translation>The archived content of test %1 is damaged (not JSON).</translation>
    </message>
    <message>
        <source>The archive %1 does not hold the file %2 (SHA-256 %3).</source>
        <translation>The archive %1 does not hold the file %2 (SHA-256 %3).</translation>
    </message>
    <message>
        <source>The file %1 in the archive %2 does not match its SHA-256.</source>
        <translation>The file %1 in the archive %2 does not match its SHA-256.</translation>
    </message>
    <message>
        <source>The folder %1 cannot be created.</source>
        <translation>The folder %1 cannot be created.</translation>
    </message>
    <message>
        <source>The file %1 cannot be written.</source>
        <translation>The file %1 cannot be written.</translation>
    </message>
    <message>
        <source>Sync uploads a folder archive to an archive server.</source>
        <translation>Sync uploads a folder archive to an archive server.</translation>
    </message>
    <message>
        <source>The archive %1 is read-only: its tests cannot be marked as synced.</source>
        <translation>The archive %1 is read-only: its tests cannot be marked as synced.</translation>
    </message>
    <message>
        <source>The server holds test %1 with other content.</source>
        <translation>The server holds test %1 with other content.</translation>
    </message>
    <message>
        <source>The version it replaces is not on the server.</source>
        <translation>The version it replaces is not on the server.</translation>
    </message>
    <message>
        <source>The test it voids is not on the server.</source>
        <translation>The test it voids is not on the server.</translation>
    </message>
    <message>
        <source>The disk of the archive is full: %1 cannot be written; nothing was saved.</source>
        <translation>The disk of the archive is full: %1 cannot be written; nothing was saved.</translation>
    </message>
    <message>
        <source>The archive&apos;s file store cannot be written (read-only): %1; nothing was saved.</source>
        <translation>The archive&apos;s file store cannot be written (read-only): %1; nothing was saved.</translation>
    </message>
    <message>
        <source>Nothing can be written into %1.</source>
        <translation>Nothing can be written into %1.</translation>
    </message>
    <message>
        <source>%1 cannot be made read-only.</source>
        <translation>%1 cannot be made read-only.</translation>
    </message>
    <message>
        <source>%1 cannot be stored.</source>
        <translation>%1 cannot be stored.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a SHA-256.</source>
        <translation>&apos;%1&apos; is not a SHA-256.</translation>
    </message>
    <message>
        <source>The store folder %1 cannot be created.</source>
        <translation>The store folder %1 cannot be created.</translation>
    </message>
    <message>
        <source>The data changed after they were read: their SHA-256 is no longer %1.</source>
        <translation>The data changed after they were read: their SHA-256 is no longer %1.</translation>
    </message>
    <message>
        <source>%1 changed after it was read: its SHA-256 is no longer %2.</source>
        <translation>%1 changed after it was read: its SHA-256 is no longer %2.</translation>
    </message>
    <message>
        <source>The file %1 is missing from the store.</source>
        <translation>The file %1 is missing from the store.</translation>
    </message>
    <message>
        <source>%1 does not match its SHA-256: it was changed.</source>
        <translation>%1 does not match its SHA-256: it was changed.</translation>
    </message>
    <message>
        <source>The database driver %1 is not installed (package %2).</source>
        <translation>The database driver %1 is not installed (package %2).</translation>
    </message>
    <message>
        <source>The archive server %1 did not accept the login without its password (put it in ~/.pgpass or PGPASSWORD).</source>
        <translation>The archive server %1 did not accept the login without its password (put it in ~/.pgpass or PGPASSWORD).</translation>
    </message>
    <message>
        <source>The archive server %1 refuses this.</source>
        <translation>The archive server %1 refuses this.</translation>
    </message>
    <message>
        <source>The archive server %1 stayed busy with other saves; nothing was saved.</source>
        <translation>The archive server %1 stayed busy with other saves; nothing was saved.</translation>
    </message>
    <message>
        <source>The disk of the archive server %1 is full; nothing was saved.</source>
        <translation>The disk of the archive server %1 is full; nothing was saved.</translation>
    </message>
    <message>
        <source>The archive on %1 is open read-only; nothing was saved.</source>
        <translation>The archive on %1 is open read-only; nothing was saved.</translation>
    </message>
    <message>
        <source>The archive server %1 reports damaged data.</source>
        <translation>The archive server %1 reports damaged data.</translation>
    </message>
    <message>
        <source>%1 holds no BrakeLab archive.</source>
        <translation>%1 holds no BrakeLab archive.</translation>
    </message>
    <message>
        <source>The archive server %1 cannot be reached: check the network and the address.</source>
        <translation>The archive server %1 cannot be reached: check the network and the address.</translation>
    </message>
    <message>
        <source>The archive server %1 reported an error.</source>
        <translation>The archive server %1 reported an error.</translation>
    </message>
    <message>
        <source>The disk of the archive %1 is full; nothing was saved.</source>
        <translation>The disk of the archive %1 is full; nothing was saved.</translation>
    </message>
    <message>
        <source>The archive %1 cannot be written (read-only); nothing was saved.</source>
        <translation>The archive %1 cannot be written (read-only); nothing was saved.</translation>
    </message>
    <message>
        <source>The archive %1 stayed locked by another program; nothing was saved.</source>
        <translation>The archive %1 stayed locked by another program; nothing was saved.</translation>
    </message>
    <message>
        <source>The archive database %1 is damaged.</source>
        <translation>The archive database %1 is damaged.</translation>
    </message>
    <message>
        <source>%1 is not a BrakeLab archive.</source>
        <translation>%1 is not a BrakeLab archive.</translation>
    </message>
    <message>
        <source>The archive database %1 reported an error.</source>
        <translation>The archive database %1 reported an error.</translation>
    </message>
    <message>
        <source>This version of BrakeLab has no statement for the database driver %1.</source>
        <translation>This version of BrakeLab has no statement for the database driver %1.</translation>
    </message>
    <message>
        <source>%1 is open read-only.</source>
        <translation>%1 is open read-only.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an archive server address; the form is postgresql://USER@HOST[:PORT]/DBNAME.</source>
        <translation>&apos;%1&apos; is not an archive server address; the form is postgresql://USER@HOST[:PORT]/DBNAME.</translation>
    </message>
    <message>
        <source>The archive server address must not hold the password: put it in ~/.pgpass (or PGPASSWORD), or let BrakeLab ask for it.</source>
        <translation>The archive server address must not hold the password: put it in ~/.pgpass (or PGPASSWORD), or let BrakeLab ask for it.</translation>
    </message>
    <message>
        <source>The signing library could not be initialised.</source>
        <translation>The signing library could not be initialised.</translation>
    </message>
    <message>
        <source>%1 exists already: a station key is never overwritten.</source>
        <translation>%1 exists already: a station key is never overwritten.</translation>
    </message>
    <message>
        <source>The public key file of the station key %1 cannot be written.</source>
        <translation>The public key file of the station key %1 cannot be written.</translation>
    </message>
    <message>
        <source>There is no station key %1.</source>
        <translation>There is no station key %1.</translation>
    </message>
    <message>
        <source>The station key %1 belongs to another user: only its owner uses it.</source>
        <translation>The station key %1 belongs to another user: only its owner uses it.</translation>
    </message>
    <message>
        <source>The station key %1 can be read or changed by other users: make it readable by its owner only.</source>
        <translation>The station key %1 can be read or changed by other users: make it readable by its owner only.</translation>
    </message>
    <message>
        <source>%1 is not a BrakeLab station key.</source>
        <translation>%1 is not a BrakeLab station key.</translation>
    </message>
    <message>
        <source>No speed: of %1 epochs with a time, %2 have a position but only %3 a speed over ground. A braking run needs the receiver&apos;s speed at every epoch. BrakeLab can still convert the positions to a run CSV (brakelab-cli convert).</source>
        <translation>No speed: of %1 epochs with a time, %2 have a position but only %3 a speed over ground. A braking run needs the receiver&apos;s speed at every epoch. BrakeLab can still convert the positions to a run CSV (brakelab-cli convert).</translation>
    </message>
    <message>
        <source>No speed: of %1 epochs with a time, %2 have a position but only %3 a speed over ground (%4). A braking run needs the receiver&apos;s speed at every epoch. BrakeLab can still convert the positions to a run CSV (brakelab-cli convert).</source>
        <translation>No speed: of %1 epochs with a time, %2 have a position but only %3 a speed over ground (%4). A braking run needs the receiver&apos;s speed at every epoch. BrakeLab can still convert the positions to a run CSV (brakelab-cli convert).</translation>
    </message>
    <message>
        <source>No position: of %1 epochs with a time, only %2 have a position (%3 have a speed). A braking run needs both at every epoch.</source>
        <translation>No position: of %1 epochs with a time, only %2 have a position (%3 have a speed). A braking run needs both at every epoch.</translation>
    </message>
    <message>
        <source>No GGA sentence: %2 of %1 epochs have the time, position and speed of RMC, but the fix quality (RTK fixed) and the height come from GGA, which the log does not hold. Record GGA together with RMC. BrakeLab can still convert the horizontal track to a run CSV (brakelab-cli convert).</source>
        <translation>No GGA sentence: %2 of %1 epochs have the time, position and speed of RMC, but the fix quality (RTK fixed) and the height come from GGA, which the log does not hold. Record GGA together with RMC. BrakeLab can still convert the horizontal track to a run CSV (brakelab-cli convert).</translation>
    </message>
    <message>
        <source>No height: %2 of %1 epochs have a time, a horizontal position and a speed, but none has a height. BrakeLab can still convert the horizontal track to a run CSV (brakelab-cli convert).</source>
        <translation>No height: %2 of %1 epochs have a time, a horizontal position and a speed, but none has a height. BrakeLab can still convert the horizontal track to a run CSV (brakelab-cli convert).</translation>
    </message>
    <message>
        <source>S_norm is corrected to %1, but the GB 7258 distance limit holds at %2: the distance is not judged (set the nominal braking speed to %2, or choose the preset of that speed).</source>
        <translation>S_norm is corrected to %1, but the GB 7258 distance limit holds at %2: the distance is not judged (set the nominal braking speed to %2, or choose the preset of that speed).</translation>
    </message>
    <message>
        <source>The initial braking speed %1 differs from the nominal %2 by more than 5 %: the vehicle did not brake at the nominal speed (6.3.4).</source>
        <translation>The initial braking speed %1 differs from the nominal %2 by more than 5 %: the vehicle did not brake at the nominal speed (6.3.4).</translation>
    </message>
    <message>
        <source>Corrected braking distance not evaluable: the initial braking speed v_a0 = %1 is more than 5 % from the nominal braking speed v&apos;0 = %2 (allowed %3 to %4; 6.3.4, 7.5).</source>
        <translation>Corrected braking distance not evaluable: the initial braking speed v_a0 = %1 is more than 5 % from the nominal braking speed v&apos;0 = %2 (allowed %3 to %4; 6.3.4, 7.5).</translation>
    </message>
    <message>
        <source>No prescribed MFDD (no limit preset): the brake coordination time refers to 75 % of the measured MFDD %1 (7.4).</source>
        <translation>No prescribed MFDD (no limit preset): the brake coordination time refers to 75 % of the measured MFDD %1 (7.4).</translation>
    </message>
    <message>
        <source>bad checksum</source>
        <translation>bad checksum</translation>
    </message>
    <message>
        <source>no checksum</source>
        <translation>no checksum</translation>
    </message>
    <message>
        <source>cut short</source>
        <translation>cut short</translation>
    </message>
    <message>
        <source>too long</source>
        <translation>too long</translation>
    </message>
    <message>
        <source>malformed</source>
        <translation>malformed</translation>
    </message>
    <message>
        <source>This is not a VBOX .vbb file: it does not begin with “VBB”.</source>
        <translation>This is not a VBOX .vbb file: it does not begin with “VBB”.</translation>
    </message>
    <message>
        <source>The VBB file is of format version %1, which this version does not know (it reads versions 1 and 2).</source>
        <translation>The VBB file is of format version %1, which this version does not know (it reads versions 1 and 2).</translation>
    </message>
    <message>
        <source>A record of type %1 in the VBB file claims more than %2 bytes: the file is damaged here.</source>
        <translation>A record of type %1 in the VBB file claims more than %2 bytes: the file is damaged here.</translation>
    </message>
    <message>
        <source>A sample of channel group %1, which the VBB file never defines: the file is damaged here.</source>
        <translation>A sample of channel group %1, which the VBB file never defines: the file is damaged here.</translation>
    </message>
    <message>
        <source>The VBB header item “%1” has value type %2, whose size is not known: the file is damaged or of a newer kind.</source>
        <translation>The VBB header item “%1” has value type %2, whose size is not known: the file is damaged or of a newer kind.</translation>
    </message>
    <message>
        <source>A binary block of the VBB file has value type %1 (13 expected): the file is damaged here.</source>
        <translation>A binary block of the VBB file has value type %1 (13 expected): the file is damaged here.</translation>
    </message>
    <message>
        <source>The VBB file holds a record of type %1, which this version does not know: the file is damaged or of a newer kind.</source>
        <translation>The VBB file holds a record of type %1, which this version does not know: the file is damaged or of a newer kind.</translation>
    </message>
    <message>
        <source>Channel group %1 of the VBB file names channel %2, which the file never defines.</source>
        <translation>Channel group %1 of the VBB file names channel %2, which the file never defines.</translation>
    </message>
    <message>
        <source>The VBB channel “%1” has value type %2, which a sample cannot hold.</source>
        <translation>The VBB channel “%1” has value type %2, which a sample cannot hold.</translation>
    </message>
    <message>
        <source>Channel group %1 of the VBB file has no channels.</source>
        <translation>Channel group %1 of the VBB file has no channels.</translation>
    </message>
    <message>
        <source>The VBB file ends inside its header (%1 bytes): it was cut short.</source>
        <translation>The VBB file ends inside its header (%1 bytes): it was cut short.</translation>
    </message>
    <message>
        <source>The VBB file ends inside a record (type %1, %2 bytes of it): it was cut short; the samples before are kept.</source>
        <translation>The VBB file ends inside a record (type %1, %2 bytes of it): it was cut short; the samples before are kept.</translation>
    </message>
    <message>
        <source>The VBB file holds no sample with time, latitude and longitude (%1 samples of other channel groups, %2 rejected).</source>
        <translation>The VBB file holds no sample with time, latitude and longitude (%1 samples of other channel groups, %2 rejected).</translation>
    </message>
    <message>
        <source>%1 messages are not decoded by this version; they are skipped.</source>
        <translation>%1 messages are not decoded by this version; they are skipped.</translation>
    </message>
    <message>
        <source>%1 frame rejected: %2 (%3 bytes).</source>
        <extracomment>a receiver frame rejected by the framer: protocol, reason, length</extracomment>
        <translation>%1 frame rejected: %2 (%3 bytes).</translation>
    </message>
    <message>
        <source>%1 unrecognised bytes skipped.</source>
        <translation>%1 unrecognised bytes skipped.</translation>
    </message>
    <message>
        <source>%1 %2 frames ignored: the log was read as %3.</source>
        <translation>%1 %2 frames ignored: the log was read as %3.</translation>
    </message>
    <message>
        <source>%1 further warnings are not listed.</source>
        <translation>%1 further warnings are not listed.</translation>
    </message>
    <message>
        <source>%1 message rejected: the %2 block has %3 bytes, at least %4 expected.</source>
        <translation>%1 message rejected: the %2 block has %3 bytes, at least %4 expected.</translation>
    </message>
    <message>
        <source>%1 message rejected: the %2 payload has %3 bytes, %4 expected.</source>
        <translation>%1 message rejected: the %2 payload has %3 bytes, %4 expected.</translation>
    </message>
    <message>
        <source>%1 message rejected: the ExtEvent offset of %2 s is implausible.</source>
        <translation>%1 message rejected: the ExtEvent offset of %2 s is implausible.</translation>
    </message>
    <message>
        <source>%1 message rejected: its length field %2 does not match the block of %3 bytes.</source>
        <translation>%1 message rejected: its length field %2 does not match the block of %3 bytes.</translation>
    </message>
    <message>
        <source>%1 message rejected: its length field %2 does not match the frame of %3 bytes.</source>
        <translation>%1 message rejected: its length field %2 does not match the frame of %3 bytes.</translation>
    </message>
    <message>
        <source>%1 message rejected: its time stamp (week %2, %3 ms) is implausible.</source>
        <translation>%1 message rejected: its time stamp (week %2, %3 ms) is implausible.</translation>
    </message>
    <message>
        <source>%1 message rejected: the %4-byte body of %2 (id %3) cannot be read.</source>
        <translation>%1 message rejected: the %4-byte body of %2 (id %3) cannot be read.</translation>
    </message>
    <message>
        <source>%1 message rejected: MARK%2TIME at week %3, %4 s (offset %5 s) is implausible.</source>
        <translation>%1 message rejected: MARK%2TIME at week %3, %4 s (offset %5 s) is implausible.</translation>
    </message>
    <message>
        <source>%1 message rejected: its log header is malformed.</source>
        <translation>%1 message rejected: its log header is malformed.</translation>
    </message>
    <message>
        <source>%1 message rejected: bad CRC.</source>
        <translation>%1 message rejected: bad CRC.</translation>
    </message>
    <message>
        <source>%1 message rejected: its log header is malformed or cut short.</source>
        <translation>%1 message rejected: its log header is malformed or cut short.</translation>
    </message>
    <message>
        <source>%1 message rejected: the %2 time of week %3 ms is beyond one week.</source>
        <translation>%1 message rejected: the %2 time of week %3 ms is beyond one week.</translation>
    </message>
    <message>
        <source>%1 message rejected: NAV-RELPOSNED version %2 with %3 payload bytes (version 0 with 40 or version 1 with 64 expected).</source>
        <translation>%1 message rejected: NAV-RELPOSNED version %2 with %3 payload bytes (version 0 with 40 or version 1 with 64 expected).</translation>
    </message>
    <message>
        <source>%1 message rejected: the TIM-TM2 rising edge at week %2, %3 ms + %4 ns is implausible.</source>
        <translation>%1 message rejected: the TIM-TM2 rising edge at week %2, %3 ms + %4 ns is implausible.</translation>
    </message>
    <message>
        <source>%1 message rejected: TIM-TM2 with the reserved time base 3.</source>
        <translation>%1 message rejected: TIM-TM2 with the reserved time base 3.</translation>
    </message>
    <message>
        <source>%1 message rejected: a frame of %2 bytes is too short.</source>
        <translation>%1 message rejected: a frame of %2 bytes is too short.</translation>
    </message>
    <message>
        <source>SBF ExtEvent without a receiver clock bias (no PVT in the last 10 minutes): the event is taken in receiver time.</source>
        <translation>SBF ExtEvent without a receiver clock bias (no PVT in the last 10 minutes): the event is taken in receiver time.</translation>
    </message>
    <message>
        <source>UBX TIM-TM2 EXTINT%1: the edge count jumped from %2 to %3; %4 rising edge(s) were missed.</source>
        <translation>UBX TIM-TM2 EXTINT%1: the edge count jumped from %2 to %3; %4 rising edge(s) were missed.</translation>
    </message>
    <message>
        <source>UBX TIM-TM2 in UTC before the stream gave GPS−UTC: %1 s assumed.</source>
        <translation>UBX TIM-TM2 in UTC before the stream gave GPS−UTC: %1 s assumed.</translation>
    </message>
    <message>
        <source>The UBX TIM-TM2 time base is receiver time; it is taken as GPS time.</source>
        <translation>The UBX TIM-TM2 time base is receiver time; it is taken as GPS time.</translation>
    </message>
    <message>
        <source>The UBX stream has no GPS week or UTC date: times are GPS seconds of day.</source>
        <translation>The UBX stream has no GPS week or UTC date: times are GPS seconds of day.</translation>
    </message>
    <message>
        <source>NovAtel event input %1: no MARK%1TIME in the stream; the events are taken from the MARK%1POS header times.</source>
        <translation>NovAtel event input %1: no MARK%1TIME in the stream; the events are taken from the MARK%1POS header times.</translation>
    </message>
    <message>
        <source>NovAtel MARK%1TIME with clock status %2 (not VALID): the event time may be off by the clock offset.</source>
        <translation>NovAtel MARK%1TIME with clock status %2 (not VALID): the event time may be off by the clock offset.</translation>
    </message>
    <message>
        <source>NovAtel MARK%1TIME and MARK%1POS differ by %2 ms.</source>
        <translation>NovAtel MARK%1TIME and MARK%1POS differ by %2 ms.</translation>
    </message>
    <message>
        <source>NovAtel MARK%1POS and MARK%1TIME differ by %2 ms.</source>
        <translation>NovAtel MARK%1POS and MARK%1TIME differ by %2 ms.</translation>
    </message>
    <message>
        <source>%1 logs with time status UNKNOWN were skipped.</source>
        <translation>%1 logs with time status UNKNOWN were skipped.</translation>
    </message>
    <message>
        <source>The NMEA date %1 disagrees with the date of the earlier sentences; the first date is kept.</source>
        <translation>The NMEA date %1 disagrees with the date of the earlier sentences; the first date is kept.</translation>
    </message>
    <message>
        <source>The NMEA stream has no date (no valid RMC or ZDA): times are GPS seconds of day.</source>
        <translation>The NMEA stream has no date (no valid RMC or ZDA): times are GPS seconds of day.</translation>
    </message>
    <message>
        <source>NMEA altitude without the geoid separation: the ellipsoidal height is unknown; the height channel is left empty.</source>
        <translation>NMEA altitude without the geoid separation: the ellipsoidal height is unknown; the height channel is left empty.</translation>
    </message>
    <message>
        <source>NMEA sentences without a checksum were accepted.</source>
        <translation>NMEA sentences without a checksum were accepted.</translation>
    </message>
    <message>
        <source>RTCM3 %1: the base station position changed; the first one is the origin of the local frame.</source>
        <translation>RTCM3 %1: the base station position changed; the first one is the origin of the local frame.</translation>
    </message>
    <message>
        <source>Row skipped: %1 is empty or invalid.</source>
        <translation>Row skipped: %1 is empty or invalid.</translation>
    </message>
    <message>
        <source>Row skipped: the time %1 s is repeated (also on line %2).</source>
        <translation>Row skipped: the time %1 s is repeated (also on line %2).</translation>
    </message>
    <message>
        <source>%1 rows skipped in all.</source>
        <translation>%1 rows skipped in all.</translation>
    </message>
    <message>
        <source>%1 brake trigger without an event time: the pedal event is taken at the sample time.</source>
        <translation>%1 brake trigger without an event time: the pedal event is taken at the sample time.</translation>
    </message>
    <message>
        <source>%1 brake trigger event time %2 s does not fit (0 &lt; t ≤ %3 s): the pedal event is taken at the sample time.</source>
        <translation>%1 brake trigger event time %2 s does not fit (0 &lt; t ≤ %3 s): the pedal event is taken at the sample time.</translation>
    </message>
    <message>
        <source>The date in the VBO header is invalid.</source>
        <translation>The date in the VBO header is invalid.</translation>
    </message>
    <message>
        <source>The VBO [column names] lack time, latitude or longitude.</source>
        <translation>The VBO [column names] lack time, latitude or longitude.</translation>
    </message>
    <message>
        <source>VBO row rejected: %1 of %2 columns; time, latitude or longitude unreadable.</source>
        <translation>VBO row rejected: %1 of %2 columns; time, latitude or longitude unreadable.</translation>
    </message>
    <message>
        <source>The %1 file has no date: times are GPS seconds of day.</source>
        <translation>The %1 file has no date: times are GPS seconds of day.</translation>
    </message>
    <message>
        <source>VBB sample rejected: time, latitude or longitude out of range.</source>
        <translation>VBB sample rejected: time, latitude or longitude out of range.</translation>
    </message>
    <message>
        <source>A pedal event without a valid time was ignored.</source>
        <translation>A pedal event without a valid time was ignored.</translation>
    </message>
    <message>
        <source>The pedal event at %1 s was ignored: it falls inside the run that started at %2 s.</source>
        <translation>The pedal event at %1 s was ignored: it falls inside the run that started at %2 s.</translation>
    </message>
    <message>
        <source>%1 epochs without time, position or speed, or out of time order, were not evaluated.</source>
        <translation>%1 epochs without time, position or speed, or out of time order, were not evaluated.</translation>
    </message>
    <message>
        <source>Deviation</source>
        <translation>Deviation</translation>
    </message>
    <message>
        <source>Started by a trigger, not by the brake pedal switch (GB/T 44415-2024 5.4.2.4)</source>
        <translation>Started by a trigger, not by the brake pedal switch (GB/T 44415-2024 5.4.2.4)</translation>
    </message>
    <message>
        <source>The log holds no brake-pedal event: connect the pedal switch to the receiver&apos;s event input (GB/T 44415-2024 5.4.2.4). To evaluate this log anyway, choose a trigger under &quot;Start of the run&quot; in the inspection form and open the log again: the deceleration above a threshold. Such runs are listed as a deviation.</source>
        <translation>The log holds no brake-pedal event: connect the pedal switch to the receiver&apos;s event input (GB/T 44415-2024 5.4.2.4). To evaluate this log anyway, choose a trigger under &quot;Start of the run&quot; in the inspection form and open the log again: the deceleration above a threshold. Such runs are listed as a deviation.</translation>
    </message>
    <message>
        <source>The log holds no brake-pedal event: connect the pedal switch to the receiver&apos;s event input (GB/T 44415-2024 5.4.2.4). To evaluate this log anyway, choose a trigger under &quot;Start of the run&quot; in the inspection form and open the log again: a channel of the log above a threshold (%1) or the deceleration. Such runs are listed as a deviation.</source>
        <translation>The log holds no brake-pedal event: connect the pedal switch to the receiver&apos;s event input (GB/T 44415-2024 5.4.2.4). To evaluate this log anyway, choose a trigger under &quot;Start of the run&quot; in the inspection form and open the log again: a channel of the log above a threshold (%1) or the deceleration. Such runs are listed as a deviation.</translation>
    </message>
    <message>
        <source>The trigger &quot;%1&quot; is not understood: write CHANNEL&gt;VALUE or decel&gt;VALUE (e.g. Brake_Pressure_Front&gt;2, decel&gt;3).</source>
        <translation>The trigger &quot;%1&quot; is not understood: write CHANNEL&gt;VALUE or decel&gt;VALUE (e.g. Brake_Pressure_Front&gt;2, decel&gt;3).</translation>
    </message>
    <message>
        <source>The trigger &quot;%1&quot;: its threshold &quot;%2&quot; is not a number (for the deceleration: a value in m/s² greater than 0).</source>
        <translation>The trigger &quot;%1&quot;: its threshold &quot;%2&quot; is not a number (for the deceleration: a value in m/s² greater than 0).</translation>
    </message>
    <message>
        <source>The trigger channel &quot;%1&quot; is not in the log. Channels in the log: %2.</source>
        <translation>The trigger channel &quot;%1&quot; is not in the log. Channels in the log: %2.</translation>
    </message>
    <message>
        <source>The trigger channel &quot;%1&quot; is not in the log: it holds no further channel; choose the deceleration as the trigger.</source>
        <translation>The trigger channel &quot;%1&quot; is not in the log: it holds no further channel; choose the deceleration as the trigger.</translation>
    </message>
    <message>
        <source>The trigger %1 found no run: the value never rises above the threshold after being at or below it (highest %2).</source>
        <translation>The trigger %1 found no run: the value never rises above the threshold after being at or below it (highest %2).</translation>
    </message>
    <message>
        <source>The trigger %1 found no run: the value never rises above the threshold after being at or below it.</source>
        <translation>The trigger %1 found no run: the value never rises above the threshold after being at or below it.</translation>
    </message>
    <message>
        <source>The receiver profile does not fit this log: field %2 of the %1 sentence should hold the %3, but it holds “%4”.</source>
        <translation>The receiver profile does not fit this log: field %2 of the %1 sentence should hold the %3, but it holds “%4”.</translation>
    </message>
    <message>
        <source>The receiver profile “%1” does not fit this log: it holds no %2 sentence.</source>
        <translation>The receiver profile “%1” does not fit this log: it holds no %2 sentence.</translation>
    </message>
    <message>
        <source>Run started by a channel of the log rising above %1, not by the brake pedal switch on the receiver&apos;s event input (GB/T 44415-2024 5.4.2.4).</source>
        <translation>Run started by a channel of the log rising above %1, not by the brake pedal switch on the receiver&apos;s event input (GB/T 44415-2024 5.4.2.4).</translation>
    </message>
    <message>
        <source>Run started by the deceleration rising above %1, not by the brake pedal switch on the receiver&apos;s event input (GB/T 44415-2024 5.4.2.4): t_a0 is later than the pedal&apos;s.</source>
        <translation>Run started by the deceleration rising above %1, not by the brake pedal switch on the receiver&apos;s event input (GB/T 44415-2024 5.4.2.4): t_a0 is later than the pedal&apos;s.</translation>
    </message>
    <message>
        <source>Instruments calibrated and within validity</source>
        <translation>Instruments calibrated and within validity</translation>
    </message>
    <message>
        <source>Receiver&apos;s certified maximum errors</source>
        <translation>Receiver&apos;s certified maximum errors</translation>
    </message>
    <message>
        <source>BeiDou and multi-frequency signals</source>
        <translation>BeiDou and multi-frequency signals</translation>
    </message>
    <message>
        <source>Pedal switch or force meter</source>
        <translation>Pedal switch or force meter</translation>
    </message>
    <message>
        <source>Preparation of the test</source>
        <translation>Preparation of the test</translation>
    </message>
    <message>
        <source>Not recorded</source>
        <translation>Not recorded</translation>
    </message>
    <message>
        <source>time</source>
        <translation>time</translation>
    </message>
    <message>
        <source>speed</source>
        <translation>speed</translation>
    </message>
    <message>
        <source>position</source>
        <translation>position</translation>
    </message>
    <message>
        <source>heading</source>
        <translation>heading</translation>
    </message>
    <message>
        <source>trigger force</source>
        <translation>trigger force</translation>
    </message>
    <message>
        <source>switch delay</source>
        <translation>switch delay</translation>
    </message>
    <message>
        <source>force error</source>
        <translation>force error</translation>
    </message>
    <message>
        <source>; </source>
        <translation>; </translation>
    </message>
    <message>
        <source>%1 not recorded</source>
        <translation>%1 not recorded</translation>
    </message>
    <message>
        <source>%1 is not a date of the form YYYY-MM-DD.</source>
        <translation>%1 is not a date of the form YYYY-MM-DD.</translation>
    </message>
    <message>
        <source>%1 lacks the entry “%2”.</source>
        <translation>%1 lacks the entry “%2”.</translation>
    </message>
    <message>
        <source>%1 is longer than %2 characters.</source>
        <translation>%1 is longer than %2 characters.</translation>
    </message>
    <message>
        <source>This file is not an instrument register: %1</source>
        <translation>This file is not an instrument register: %1</translation>
    </message>
    <message>
        <source>This file is not an instrument register: it has no list “instruments”.</source>
        <translation>This file is not an instrument register: it has no list “instruments”.</translation>
    </message>
    <message>
        <source>The instrument register holds more than %1 instruments.</source>
        <translation>The instrument register holds more than %1 instruments.</translation>
    </message>
    <message>
        <source>Two instruments in service have the serial number %1.</source>
        <translation>Two instruments in service have the serial number %1.</translation>
    </message>
    <message>
        <source>No instrument register: the instruments and their calibration are not recorded (ISO/IEC 17025 6.4).</source>
        <translation>No instrument register: the instruments and their calibration are not recorded (ISO/IEC 17025 6.4).</translation>
    </message>
    <message>
        <source>The instrument register holds %1 receivers and neither the log nor the chosen receiver serial number names one of them.</source>
        <translation>The instrument register holds %1 receivers and neither the log nor the chosen receiver serial number names one of them.</translation>
    </message>
    <message>
        <source>No test date: the calibration certificates cannot be judged.</source>
        <translation>No test date: the calibration certificates cannot be judged.</translation>
    </message>
    <message>
        <source>Not in the instrument register: %1.</source>
        <translation>Not in the instrument register: %1.</translation>
    </message>
    <message>
        <source>Calibration certificate not valid on the test date: %1.</source>
        <translation>Calibration certificate not valid on the test date: %1.</translation>
    </message>
    <message>
        <source>Calibration certificate expired %1 day(s) before the test: %2.</source>
        <translation>Calibration certificate expired %1 day(s) before the test: %2.</translation>
    </message>
    <message>
        <source>No calibration certificate valid on the test date (none with number and validity, or one issued after the test): %1.</source>
        <translation>No calibration certificate valid on the test date (none with number and validity, or one issued after the test): %1.</translation>
    </message>
    <message>
        <source>Calibration certificate expires in %1 day(s): %2.</source>
        <translation>Calibration certificate expires in %1 day(s): %2.</translation>
    </message>
    <message>
        <source>The receiver&apos;s certificate states no maximum error (GB/T 44415-2024 5.4.1.5 Table 1).</source>
        <translation>The receiver&apos;s certificate states no maximum error (GB/T 44415-2024 5.4.1.5 Table 1).</translation>
    </message>
    <message>
        <source>Certified maximum error above GB/T 44415-2024 Table 1 (%1 of the allowed): %2.</source>
        <translation>Certified maximum error above GB/T 44415-2024 Table 1 (%1 of the allowed): %2.</translation>
    </message>
    <message>
        <source>The signals used are recorded neither in the log nor in the instrument register (5.4.1.1).</source>
        <translation>The signals used are recorded neither in the log nor in the instrument register (5.4.1.1).</translation>
    </message>
    <message>
        <source>BeiDou not used (5.4.1.1); constellations: %1.</source>
        <translation>BeiDou not used (5.4.1.1); constellations: %1.</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <source>Not multi-frequency (5.4.1.1): at most %1 band(s) of one constellation: %2.</source>
        <translation>Not multi-frequency (5.4.1.1): at most %1 band(s) of one constellation: %2.</translation>
    </message>
    <message>
        <source>No pedal switch or force meter with trigger force, delay or force error in the instrument register (5.4.2).</source>
        <translation>No pedal switch or force meter with trigger force, delay or force error in the instrument register (5.4.2).</translation>
    </message>
    <message>
        <source>Pedal device outside GB/T 44415-2024 5.4.2 (%1 of the limit): %2.</source>
        <translation>Pedal device outside GB/T 44415-2024 5.4.2 (%1 of the limit): %2.</translation>
    </message>
    <message>
        <source>Preparation not done: %1.</source>
        <translation>Preparation not done: %1.</translation>
    </message>
    <message>
        <source>Preparation not answered: %1.</source>
        <translation>Preparation not answered: %1.</translation>
    </message>
    <message>
        <source>%1 not recorded: %2</source>
        <translation>%1 not recorded: %2</translation>
    </message>
    <message>
        <source>The server address setting &apos;%1&apos; is not taken.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The certificate file %2 (%1) cannot be read.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The client key %1 can be read or changed by other users: make it readable by its owner only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The archive server %1 offers no encrypted connection: ask the station&apos;s IT to turn TLS on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The archive server %1 was refused: its certificate is not signed by the station&apos;s CA certificate %2. This may not be the station&apos;s server.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The archive server %1 was refused: its certificate is for another host name than %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The archive server %1 was refused: its certificate has expired or is not yet valid.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The archive server %1 refused the client certificate of %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrong passphrase for the station key %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The station key %1 is stored without a passphrase: whoever copies the file can seal records. Protect it with a passphrase.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The two passphrases differ.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The passphrase must have at least %1 characters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The station key %1 is protected by a passphrase already.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is %3 bytes long: BrakeLab takes at most %2 bytes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has %3 characters: BrakeLab takes at most %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The connection to the archive server %1 would not be encrypted and verified. A server on another machine needs sslmode=verify-full and the station&apos;s CA certificate: set them in Preferences.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The archive server %1 asks %2 for a client certificate: set the certificate and its key in Preferences.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is not UTF-8 text without NUL characters (at byte %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The station key %1 is damaged: its parts do not match. Restore it from its backup.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The station key %1 is protected by a passphrase, and it has not been entered: BrakeLab asks for it after the start and after Preferences.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plate number</source>
        <translation type="unfinished">Plate number</translation>
    </message>
    <message>
        <source>Vehicle identification number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make and model</source>
        <translation type="unfinished">Make and model</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation type="unfinished">Operator</translation>
    </message>
    <message>
        <source>Test site</source>
        <translation type="unfinished">Test site</translation>
    </message>
    <message>
        <source>Station</source>
        <translation type="unfinished">Station</translation>
    </message>
    <message>
        <source>Reviewer</source>
        <translation type="unfinished">Reviewer</translation>
    </message>
    <message>
        <source>%1 must be 0 (the adaptive number of trials) or a whole number from %2 to %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>within 5.4.2.1-5.4.2.3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gap-free recording before the pedal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>valid on the test date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>within Table 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>BDS, ≥ 2 frequency bands</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>each item met or not applicable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only %1 recorded before the pedal (required %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Judged over the %1 recorded before the pedal instead of %2 (6.3.4).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>brakelab::ui::LivePanel</name>
    <message>
        <source>Recording folder</source>
        <translation>Recording folder</translation>
    </message>
    <message>
        <source>Choose the receiver&apos;s serial port first.</source>
        <translation>Choose the receiver&apos;s serial port first.</translation>
    </message>
    <message>
        <source>The recording folder %1 cannot be created.</source>
        <translation>The recording folder %1 cannot be created.</translation>
    </message>
    <message>
        <source>The recorder could not be started.</source>
        <translation>The recorder could not be started.</translation>
    </message>
    <message>
        <source>Recording started: %1</source>
        <translation>Recording started: %1</translation>
    </message>
    <message>
        <source>Recording stopped with an error: %1</source>
        <translation>Recording stopped with an error: %1</translation>
    </message>
    <message>
        <source>Recording stopped; the journal is closed.</source>
        <translation>Recording stopped; the journal is closed.</translation>
    </message>
    <message>
        <source>No fix</source>
        <translation>No fix</translation>
    </message>
    <message>
        <source>Single point (no corrections)</source>
        <translation>Single point (no corrections)</translation>
    </message>
    <message>
        <source>Differential (DGNSS)</source>
        <translation>Differential (DGNSS)</translation>
    </message>
    <message>
        <source>PPS</source>
        <translation>PPS</translation>
    </message>
    <message>
        <source>RTK fixed</source>
        <translation>RTK fixed</translation>
    </message>
    <message>
        <source>RTK float</source>
        <translation>RTK float</translation>
    </message>
    <message>
        <source>Dead reckoning</source>
        <translation>Dead reckoning</translation>
    </message>
    <message>
        <source>Manual input</source>
        <translation>Manual input</translation>
    </message>
    <message>
        <source>Simulated</source>
        <translation>Simulated</translation>
    </message>
    <message>
        <source>Unknown (%1)</source>
        <translation>Unknown (%1)</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Starting…</translation>
    </message>
    <message>
        <source>Not recording</source>
        <translation>Not recording</translation>
    </message>
    <message>
        <source>Waiting for %1…</source>
        <translation>Waiting for %1…</translation>
    </message>
    <message>
        <source>Recording from %1 at %2 Bd</source>
        <translation>Recording from %1 at %2 Bd</translation>
    </message>
    <message>
        <source>Link lost, reconnecting to %1…</source>
        <translation>Link lost, reconnecting to %1…</translation>
    </message>
    <message>
        <source>Cannot open %1</source>
        <translation>Cannot open %1</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>Waiting for the pedal</source>
        <translation>Waiting for the pedal</translation>
    </message>
    <message>
        <source>Braking</source>
        <translation>Braking</translation>
    </message>
    <message>
        <source>Standstill, run ends shortly</source>
        <translation>Standstill, run ends shortly</translation>
    </message>
    <message>
        <source>%1 epochs, %2 pedal events, %3 runs, %4 notices</source>
        <translation>%1 epochs, %2 pedal events, %3 runs, %4 notices</translation>
    </message>
    <message>
        <source>Receiver disconnected: reconnecting, the journal continues.</source>
        <translation>Receiver disconnected: reconnecting, the journal continues.</translation>
    </message>
    <message>
        <source>Bytes arrive but nothing decodes: check the baud rate and the receiver&apos;s output messages.</source>
        <translation>Bytes arrive but nothing decodes: check the baud rate and the receiver&apos;s output messages.</translation>
    </message>
    <message>
        <source>No epoch for %1.</source>
        <translation>No epoch for %1.</translation>
    </message>
    <message>
        <source>Update rate %1 Hz is below 20 Hz (GB/T 44415 5.4.1.3).</source>
        <translation>Update rate %1 Hz is below 20 Hz (GB/T 44415 5.4.1.3).</translation>
    </message>
    <message>
        <source>The fix is not RTK fixed (%1): runs now are not valid (6.2.6).</source>
        <translation>The fix is not RTK fixed (%1): runs now are not valid (6.2.6).</translation>
    </message>
    <message>
        <source>No brake pedal event input seen yet: check the pedal switch on the receiver&apos;s event input.</source>
        <translation>No brake pedal event input seen yet: check the pedal switch on the receiver&apos;s event input.</translation>
    </message>
    <message>
        <source>Stop without pedal event from %1 (mean deceleration %2): not evaluated, no run is guessed.</source>
        <translation>Stop without pedal event from %1 (mean deceleration %2): not evaluated, no run is guessed.</translation>
    </message>
    <message>
        <source>Was the brake pedal switch pressed?</source>
        <translation>Was the brake pedal switch pressed?</translation>
    </message>
    <message>
        <source>No pedal event has been seen in this session: is the pedal switch connected?</source>
        <translation>No pedal event has been seen in this session: is the pedal switch connected?</translation>
    </message>
    <message>
        <source>The fix left RTK fixed.</source>
        <translation>The fix left RTK fixed.</translation>
    </message>
    <message>
        <source>The receiver link was lost and reopened; the gap is marked in the journal.</source>
        <translation>The receiver link was lost and reopened; the gap is marked in the journal.</translation>
    </message>
    <message>
        <source>Receiver</source>
        <translation>Receiver</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>Baud rate</source>
        <translation>Baud rate</translation>
    </message>
    <message>
        <source>Folder</source>
        <translation>Folder</translation>
    </message>
    <message>
        <source>Refresh the list of serial ports</source>
        <translation>Refresh the list of serial ports</translation>
    </message>
    <message>
        <source>Choose the recording folder (each recording gets a subfolder)</source>
        <translation>Choose the recording folder (each recording gets a subfolder)</translation>
    </message>
    <message>
        <source>Start recording</source>
        <translation>Start recording</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stop</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Connection</translation>
    </message>
    <message>
        <source>Fix</source>
        <translation>Fix</translation>
    </message>
    <message>
        <source>Satellites</source>
        <translation>Satellites</translation>
    </message>
    <message>
        <source>Update rate</source>
        <translation>Update rate</translation>
    </message>
    <message>
        <source>Correction age</source>
        <translation>Correction age</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Speed</translation>
    </message>
    <message>
        <source>Heading</source>
        <translation>Heading</translation>
    </message>
    <message>
        <source>Since last epoch</source>
        <translation>Since last epoch</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <source>Received</source>
        <translation>Received</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Recording</translation>
    </message>
    <message>
        <source>Live speed (last 60 s)</source>
        <translation>Live speed (last 60 s)</translation>
    </message>
    <message>
        <source>Notices</source>
        <translation>Notices</translation>
    </message>
    <message>
        <source>No USB details (a built-in serial port or a virtual one)</source>
        <translation>No USB details (a built-in serial port or a virtual one)</translation>
    </message>
    <message>
        <source>No serial port found: plug the receiver in, then refresh the list.</source>
        <translation>No serial port found: plug the receiver in, then refresh the list.</translation>
    </message>
    <message>
        <source>Not in the list of ports: the name is used as typed.</source>
        <translation>Not in the list of ports: the name is used as typed.</translation>
    </message>
    <message>
        <source>serial number %1</source>
        <translation>serial number %1</translation>
    </message>
    <message>
        <source>USB %1:%2</source>
        <translation>USB %1:%2</translation>
    </message>
    <message>
        <source>Permission denied on %1: this user may not open it (%2).</source>
        <translation>Permission denied on %1: this user may not open it (%2).</translation>
    </message>
    <message>
        <source>Permission denied on %1: this user was added to the group “%2”, but this login started before that. Log out and log in again (or restart the computer), then start the recording again.</source>
        <translation>Permission denied on %1: this user was added to the group “%2”, but this login started before that. Log out and log in again (or restart the computer), then start the recording again.</translation>
    </message>
    <message>
        <source>Permission denied on %1: the port belongs to the group “%2” and this user is not in it. In a terminal run
    sudo usermod -aG %2 $USER
then log out and log in again (or restart the computer), then start the recording again.</source>
        <translation>Permission denied on %1: the port belongs to the group “%2” and this user is not in it. In a terminal run
    sudo usermod -aG %2 $USER
then log out and log in again (or restart the computer), then start the recording again.</translation>
    </message>
    <message>
        <source>%1 is in use by another program (%2, process %3). Close that program, then start the recording again.</source>
        <translation>%1 is in use by another program (%2, process %3). Close that program, then start the recording again.</translation>
    </message>
    <message>
        <source>%1 is in use by another program (a terminal program, another recorder, gpsd or ModemManager). Close it, then start the recording again.</source>
        <translation>%1 is in use by another program (a terminal program, another recorder, gpsd or ModemManager). Close it, then start the recording again.</translation>
    </message>
    <message>
        <source>The receiver with serial number %1 is not connected. Plug it in: it is found under whatever name it gets.</source>
        <translation>The receiver with serial number %1 is not connected. Plug it in: it is found under whatever name it gets.</translation>
    </message>
    <message>
        <source>%1 does not exist: the receiver is not plugged in, or it has another name now. Plug it in and refresh the list of ports.</source>
        <translation>%1 does not exist: the receiver is not plugged in, or it has another name now. Plug it in and refresh the list of ports.</translation>
    </message>
    <message>
        <source>The receiver on %1 was unplugged, or its cable lost contact, at %2. Plug it in again: the recording continues, nothing received so far is lost.</source>
        <translation>The receiver on %1 was unplugged, or its cable lost contact, at %2. Plug it in again: the recording continues, nothing received so far is lost.</translation>
    </message>
    <message>
        <source>%1 is open, but nothing arrives: no receiver on this port? Check that the receiver is switched on, connected to this port and sends its output on it.</source>
        <translation>%1 is open, but nothing arrives: no receiver on this port? Check that the receiver is switched on, connected to this port and sends its output on it.</translation>
    </message>
    <message>
        <source>Bytes arrive on %1 but nothing decodes: check the baud rate and the receiver&apos;s output messages.</source>
        <translation>Bytes arrive on %1 but nothing decodes: check the baud rate and the receiver&apos;s output messages.</translation>
    </message>
    <message>
        <source>%1 cannot be opened: %2</source>
        <translation>%1 cannot be opened: %2</translation>
    </message>
    <message>
        <source>Not recording: see below</source>
        <translation>Not recording: see below</translation>
    </message>
    <message>
        <source>Receiver lost: reconnecting</source>
        <translation>Receiver lost: reconnecting</translation>
    </message>
    <message>
        <source>Waiting for the receiver</source>
        <translation>Waiting for the receiver</translation>
    </message>
    <message>
        <source>Connected, no position yet</source>
        <translation>Connected, no position yet</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>Initial speed v_a0</source>
        <translation>Initial speed v_a0</translation>
    </message>
    <message>
        <source>Braking distance S</source>
        <translation>Braking distance S</translation>
    </message>
    <message>
        <source>MFDD</source>
        <translation>MFDD</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <source>Last run: none yet in this recording</source>
        <translation>Last run: none yet in this recording</translation>
    </message>
    <message>
        <source>Last run: none</source>
        <translation>Last run: none</translation>
    </message>
    <message>
        <source>Last run: run %1 of this recording</source>
        <translation>Last run: run %1 of this recording</translation>
    </message>
    <message>
        <source>Run %1: recording interrupted at %2 (receiver disconnected); not judged.</source>
        <translation>Run %1: recording interrupted at %2 (receiver disconnected); not judged.</translation>
    </message>
    <message>
        <source>Run %1 could not be evaluated: %2</source>
        <translation>Run %1 could not be evaluated: %2</translation>
    </message>
    <message>
        <source>no braking run was found in its data.</source>
        <translation>no braking run was found in its data.</translation>
    </message>
    <message>
        <source>The receiver&apos;s epochs do not advance in time (%1, after %2): they are not used. Was the receiver restarted or another one plugged in? Stop and start the recording.</source>
        <translation>The receiver&apos;s epochs do not advance in time (%1, after %2): they are not used. Was the receiver restarted or another one plugged in? Stop and start the recording.</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::LiveSpeedChart</name>
    <message>
        <source>Time before the last epoch (s)</source>
        <translation>Time before the last epoch (s)</translation>
    </message>
    <message>
        <source>Speed (%1)</source>
        <translation>Speed (%1)</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::MainWindow</name>
    <message>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Open &amp;recent</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Settings</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Open…</translation>
    </message>
    <message>
        <source>Open logs or a session (several files: several runs)</source>
        <translation>Open logs or a session (several files: several runs)</translation>
    </message>
    <message>
        <source>&amp;Save session</source>
        <translation>&amp;Save session</translation>
    </message>
    <message>
        <source>Save session &amp;as…</source>
        <translation>Save session &amp;as…</translation>
    </message>
    <message>
        <source>&amp;New session</source>
        <translation>&amp;New session</translation>
    </message>
    <message>
        <source>&amp;Remove the selected run&apos;s file</source>
        <translation>&amp;Remove the selected run&apos;s file</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <source>Whole log</source>
        <translation>Whole log</translation>
    </message>
    <message>
        <source>Show the speed of the whole log with every pedal event</source>
        <translation>Show the speed of the whole log with every pedal event</translation>
    </message>
    <message>
        <source>Reset zoom</source>
        <translation>Reset zoom</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Preferences…</translation>
    </message>
    <message>
        <source>&amp;About BrakeLab</source>
        <translation>&amp;About BrakeLab</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>Inspection data (GB/T 44415-2024 Table A.1)</source>
        <translation>Inspection data (GB/T 44415-2024 Table A.1)</translation>
    </message>
    <message>
        <source>Open a log: File &gt; Open, drag and drop, or the command line.</source>
        <translation>Open a log: File &gt; Open, drag and drop, or the command line.</translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) in the session</source>
        <translation>
            <numerusform>%n run in the session</numerusform>
            <numerusform>%n runs in the session</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot open the session</source>
        <translation>Cannot open the session</translation>
    </message>
    <message>
        <source>%1 could not be opened: %2</source>
        <translation>%1 could not be opened: %2</translation>
    </message>
    <message>
        <source>%1 is not a valid BrakeLab session.

%2</source>
        <translation>%1 is not a valid BrakeLab session.

%2</translation>
    </message>
    <message>
        <source>Cannot save the session</source>
        <translation>Cannot save the session</translation>
    </message>
    <message>
        <source>%1 could not be written: %2</source>
        <translation>%1 could not be written: %2</translation>
    </message>
    <message>
        <source>Session saved to %1</source>
        <translation>Session saved to %1</translation>
    </message>
    <message>
        <source>Some files could not be loaded</source>
        <translation>Some files could not be loaded</translation>
    </message>
    <message>
        <source>Loading %1 (%2 of %3)…</source>
        <translation>Loading %1 (%2 of %3)…</translation>
    </message>
    <message>
        <source>reading</source>
        <translation>reading</translation>
    </message>
    <message>
        <source>decoding</source>
        <translation>decoding</translation>
    </message>
    <message>
        <source>evaluating</source>
        <translation>evaluating</translation>
    </message>
    <message>
        <source>%1: the results differ from the ones saved in the session (different BrakeLab version?)</source>
        <translation>%1: the results differ from the ones saved in the session (different BrakeLab version?)</translation>
    </message>
    <message>
        <source>Loading cancelled</source>
        <translation>Loading cancelled</translation>
    </message>
    <message>
        <source>%1 changed since the session was saved (SHA-256 differs); it was not loaded.</source>
        <translation>%1 changed since the session was saved (SHA-256 differs); it was not loaded.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Runs (%1)</source>
        <translation>Runs (%1)</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <source>Untitled session</source>
        <translation>Untitled session</translation>
    </message>
    <message>
        <source>%1[*] — BrakeLab</source>
        <translation>%1[*] — BrakeLab</translation>
    </message>
    <message>
        <source>Open logs</source>
        <translation>Open logs</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>Save session</translation>
    </message>
    <message>
        <source>BrakeLab sessions (*.brakelab)</source>
        <translation>BrakeLab sessions (*.brakelab)</translation>
    </message>
    <message>
        <source>Re-evaluate the open session with the new filtering setting?</source>
        <translation>Re-evaluate the open session with the new filtering setting?</translation>
    </message>
    <message>
        <source>About BrakeLab</source>
        <translation>About BrakeLab</translation>
    </message>
    <message>
        <source>BrakeLab %1

GNSS braking road tests after GB/T 44415-2024, judged against GB 7258-2017.
Licence: GPL-3.0-or-later.</source>
        <translation>BrakeLab %1

GNSS braking road tests after GB/T 44415-2024, judged against GB 7258-2017.
Licence: GPL-3.0-or-later.</translation>
    </message>
    <message>
        <source>Unsaved session</source>
        <translation>Unsaved session</translation>
    </message>
    <message>
        <source>The session has unsaved changes. Save them?</source>
        <translation>The session has unsaved changes. Save them?</translation>
    </message>
    <message>
        <source>Live recording</source>
        <translation>Live recording</translation>
    </message>
    <message>
        <source>Record from a GNSS receiver on a serial port; runs are evaluated as they end</source>
        <translation>Record from a GNSS receiver on a serial port; runs are evaluated as they end</translation>
    </message>
    <message>
        <source>%1: the journal could not be marked recovered: %2</source>
        <translation>%1: the journal could not be marked recovered: %2</translation>
    </message>
    <message numerus="yes">
        <source>Recording recovered: %n run(s) loaded</source>
        <translation>
            <numerusform>Recording recovered: %n run loaded</numerusform>
            <numerusform>Recording recovered: %n runs loaded</numerusform>
        </translation>
    </message>
    <message>
        <source>Live run %1</source>
        <translation>Live run %1</translation>
    </message>
    <message>
        <source>Live run %1 evaluated and added to the session</source>
        <translation>Live run %1 evaluated and added to the session</translation>
    </message>
    <message>
        <source>Recover recording</source>
        <translation>Recover recording</translation>
    </message>
    <message>
        <source>The recording in %1 was not closed cleanly (%2 bytes received%3). The program or the computer stopped while recording; every byte received is in its journal.

Recover it now and load its runs into the session?</source>
        <translation>The recording in %1 was not closed cleanly (%2 bytes received%3). The program or the computer stopped while recording; every byte received is in its journal.

Recover it now and load its runs into the session?</translation>
    </message>
    <message>
        <source>, started %1</source>
        <translation>, started %1</translation>
    </message>
    <message numerus="yes">
        <source>Re-evaluating %n run(s)…</source>
        <translation>
            <numerusform>Re-evaluating %n run…</numerusform>
            <numerusform>Re-evaluating %n runs…</numerusform>
        </translation>
    </message>
    <message>
        <source>Stop the Monte Carlo evaluation: the uncertainties are then those of the law of propagation (GUM).</source>
        <translation>Stop the Monte Carlo evaluation: the uncertainties are then those of the law of propagation (GUM).</translation>
    </message>
    <message numerus="yes">
        <source>Monte Carlo uncertainty of %n run(s)…</source>
        <translation>
            <numerusform>Monte Carlo uncertainty of %n run…</numerusform>
            <numerusform>Monte Carlo uncertainty of %n runs…</numerusform>
        </translation>
    </message>
    <message>
        <source>Monte Carlo evaluation cancelled: the uncertainties shown are those of the law of propagation (GUM).</source>
        <translation>Monte Carlo evaluation cancelled: the uncertainties shown are those of the law of propagation (GUM).</translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation>Preferences</translation>
    </message>
    <message>
        <source>Re-evaluate the open session with the new filtering and measurement uncertainty settings?</source>
        <translation>Re-evaluate the open session with the new filtering and measurement uncertainty settings?</translation>
    </message>
    <message>
        <source>Re-evaluate the open session with the new measurement uncertainty settings?</source>
        <translation>Re-evaluate the open session with the new measurement uncertainty settings?</translation>
    </message>
    <message>
        <source>Archived test %1</source>
        <translation>Archived test %1</translation>
    </message>
    <message>
        <source>The session has unsaved changes, and a recording is running. The recording is stopped first; a run in progress is added to the session.

Save the session?</source>
        <translation>The session has unsaved changes, and a recording is running. The recording is stopped first; a run in progress is added to the session.

Save the session?</translation>
    </message>
    <message>
        <source>A recording is running. Stop it and quit?</source>
        <translation>A recording is running. Stop it and quit?</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Recording</translation>
    </message>
    <message>
        <source>The session has unsaved changes. Save them before the session is replaced?</source>
        <translation>The session has unsaved changes. Save them before the session is replaced?</translation>
    </message>
    <message>
        <source>%1: the run braked at %2 is not judged: recording interrupted at %3 (receiver disconnected).</source>
        <translation>%1: the run braked at %2 is not judged: recording interrupted at %3 (receiver disconnected).</translation>
    </message>
    <message>
        <source>Logs and sessions (%1 *.brakelab);;BrakeLab sessions (*.brakelab);;All files (*)</source>
        <translation>Logs and sessions (%1 *.brakelab);;BrakeLab sessions (*.brakelab);;All files (*)</translation>
    </message>
    <message>
        <source>Test %1 is void since %2 (voided by %3: %4).

It is open for review. Every record printed or exported from this session is marked void on every page.</source>
        <translation>Test %1 is void since %2 (voided by %3: %4).

It is open for review. Every record printed or exported from this session is marked void on every page.</translation>
    </message>
    <message>
        <source>Test %1 is void: its records are printed marked void</source>
        <translation>Test %1 is void: its records are printed marked void</translation>
    </message>
    <message>
        <source>A void test</source>
        <translation>A void test</translation>
    </message>
    <message>
        <source>Archived test %1 (void)</source>
        <translation>Archived test %1 (void)</translation>
    </message>
    <message numerus="yes">
        <source>%n message(s) from reading the logs, listed at the end of the results</source>
        <translation>
            <numerusform>%n message from reading the logs, listed at the end of the results</numerusform>
            <numerusform>%n messages from reading the logs, listed at the end of the results</numerusform>
        </translation>
    </message>
    <message>
        <source>The instrument register is the station archive&apos;s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The instrument register was saved to the station archive (%n instrument(s) with a new version).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Instrument register</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The instrument register is kept on this computer and used for the evaluations, but it could not be saved to the station archive; it is saved there at the next chance.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Your changes to the instrument register are kept on this computer only: only a supervisor changes the station server&apos;s register.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The instrument register was read from the station archive.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluating runs: %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>brakelab::ui::PassphraseDialog</name>
    <message>
        <source>Station key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The station key %1 (fingerprint %2) seals the records and the archived tests of this computer. Enter its passphrase: BrakeLab keeps the unlocked key in memory only, until it quits.

Skip: no record is sealed, and so none is issued, until the passphrase is entered (after Preferences, or at the next start).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Passphrase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unlock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skip</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protect the station key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The station key %1 (fingerprint %2) is stored without a passphrase: whoever copies the file can seal records. Choose a passphrase of at least %3 characters; BrakeLab asks for it once after each start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change the passphrase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the current passphrase of the station key %1 (fingerprint %2), then the new one twice (at least %3 characters).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Current passphrase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New passphrase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repeat the new passphrase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished">Cancel</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::PreparationFormWidget</name>
    <message>
        <source>Receiver</source>
        <translation>Receiver</translation>
    </message>
    <message>
        <source>Pedal device</source>
        <translation>Pedal device</translation>
    </message>
    <message>
        <source>Asked once per test (GB/T 44415-2024 clause 6, site 5.2.1 and 5.2.3). A required item answered No stops the result; an item not answered is listed as not recorded.</source>
        <translation>Asked once per test (GB/T 44415-2024 clause 6, site 5.2.1 and 5.2.3). A required item answered No stops the result; an item not answered is listed as not recorded.</translation>
    </message>
    <message>
        <source>not answered</source>
        <translation>not answered</translation>
    </message>
    <message>
        <source>Yes</source>
        <translation>Yes</translation>
    </message>
    <message>
        <source>No</source>
        <translation>No</translation>
    </message>
    <message>
        <source>Not applicable</source>
        <translation>Not applicable</translation>
    </message>
    <message>
        <source>note</source>
        <translation>note</translation>
    </message>
    <message>
        <source>the one the log names, else the only one</source>
        <translation>the one the log names, else the only one</translation>
    </message>
    <message>
        <source>the only one in the register</source>
        <translation>the only one in the register</translation>
    </message>
    <message>
        <source>%1 %2, serial number %3</source>
        <translation>%1 %2, serial number %3</translation>
    </message>
    <message>
        <source>No instrument register: Preferences &gt; Instruments</source>
        <translation>No instrument register: Preferences &gt; Instruments</translation>
    </message>
    <message>
        <source>%1 of %2 items answered.</source>
        <translation>%1 of %2 items answered.</translation>
    </message>
    <message>
        <source>%1 of %2 items answered. Not met: %3. The result is not issued.</source>
        <translation>%1 of %2 items answered. Not met: %3. The result is not issued.</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
</context>
<context>
    <name>brakelab::ui::ReportActions</name>
    <message>
        <source>&amp;Print record…</source>
        <translation>&amp;Print record…</translation>
    </message>
    <message>
        <source>Print pre&amp;view…</source>
        <translation>Print pre&amp;view…</translation>
    </message>
    <message>
        <source>Export record as &amp;PDF…</source>
        <translation>Export record as &amp;PDF…</translation>
    </message>
    <message>
        <source>Export results as &amp;CSV…</source>
        <translation>Export results as &amp;CSV…</translation>
    </message>
    <message>
        <source>Export results as &amp;JSON…</source>
        <translation>Export results as &amp;JSON…</translation>
    </message>
    <message>
        <source>Station and reviewer…</source>
        <translation>Station and reviewer…</translation>
    </message>
    <message>
        <source>Print preview</source>
        <translation>Print preview</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Export record as PDF</source>
        <translation>Export record as PDF</translation>
    </message>
    <message>
        <source>Export results as CSV</source>
        <translation>Export results as CSV</translation>
    </message>
    <message>
        <source>Export results as JSON</source>
        <translation>Export results as JSON</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>Cannot write %1: %2</translation>
    </message>
    <message>
        <source>Station and reviewer</source>
        <translation>Station and reviewer</translation>
    </message>
    <message>
        <source>Inspection body</source>
        <translation>Inspection body</translation>
    </message>
    <message>
        <source>Reviewer</source>
        <translation>Reviewer</translation>
    </message>
    <message>
        <source>Print</source>
        <translation>Print</translation>
    </message>
    <message>
        <source>The printer cannot be opened.</source>
        <translation>The printer cannot be opened.</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::ResultsView</name>
    <message>
        <source>Item</source>
        <translation>Item</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Value</translation>
    </message>
    <message>
        <source>Limit</source>
        <translation>Limit</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <source>Clause</source>
        <translation>Clause</translation>
    </message>
    <message>
        <source>Open a log (File &gt; Open) or drop it here.</source>
        <translation>Open a log (File &gt; Open) or drop it here.</translation>
    </message>
    <message>
        <source>Run %1: INVALID — %2</source>
        <translation>Run %1: INVALID — %2</translation>
    </message>
    <message>
        <source>Run %1: PASS — valid run, every GB 7258 limit met</source>
        <translation>Run %1: PASS — valid run, every GB 7258 limit met</translation>
    </message>
    <message>
        <source>Run %1: FAIL — %2</source>
        <translation>Run %1: FAIL — %2</translation>
    </message>
    <message>
        <source>Run %1: valid, not judged — choose a GB 7258 preset</source>
        <translation>Run %1: valid, not judged — choose a GB 7258 preset</translation>
    </message>
    <message>
        <source>Results (GB/T 44415-2024 clause 7)</source>
        <translation>Results (GB/T 44415-2024 clause 7)</translation>
    </message>
    <message>
        <source>Initial braking speed v_a0</source>
        <translation>Initial braking speed v_a0</translation>
    </message>
    <message>
        <source>Braking distance S</source>
        <translation>Braking distance S</translation>
    </message>
    <message>
        <source>Mean fully developed deceleration MFDD</source>
        <translation>Mean fully developed deceleration MFDD</translation>
    </message>
    <message>
        <source>v_b = %1, v_e = %2, S_b = %3, S_e = %4</source>
        <translation>v_b = %1, v_e = %2, S_b = %3, S_e = %4</translation>
    </message>
    <message>
        <source>Brake coordination time t_r</source>
        <translation>Brake coordination time t_r</translation>
    </message>
    <message>
        <source>threshold %1 (%2)</source>
        <translation>threshold %1 (%2)</translation>
    </message>
    <message>
        <source>Corrected braking distance S_norm (at %1)</source>
        <translation>Corrected braking distance S_norm (at %1)</translation>
    </message>
    <message>
        <source>Yaw angle Δψ</source>
        <translation>Yaw angle Δψ</translation>
    </message>
    <message>
        <source>ψ_a0 = %1, ψ_d = %2</source>
        <translation>ψ_a0 = %1, ψ_d = %2</translation>
    </message>
    <message>
        <source>Stop offset from the baseline d</source>
        <translation>Stop offset from the baseline d</translation>
    </message>
    <message>
        <source>signed (+ left of travel): %1</source>
        <translation>signed (+ left of travel): %1</translation>
    </message>
    <message>
        <source>Lateral path deviation</source>
        <translation>Lateral path deviation</translation>
    </message>
    <message>
        <source> (leaves the lane)</source>
        <translation> (leaves the lane)</translation>
    </message>
    <message>
        <source> (inside)</source>
        <translation> (inside)</translation>
    </message>
    <message>
        <source>Lane departure Δd</source>
        <translation>Lane departure Δd</translation>
    </message>
    <message>
        <source>W_x = %1, L = %2, W = %3</source>
        <translation>W_x = %1, L = %2, W = %3</translation>
    </message>
    <message>
        <source>Verdict, GB 7258-2017: %1</source>
        <translation>Verdict, GB 7258-2017: %1</translation>
    </message>
    <message>
        <source>Verdict, GB 7258-2017: no preset chosen</source>
        <translation>Verdict, GB 7258-2017: no preset chosen</translation>
    </message>
    <message>
        <source>S_norm %1, MFDD %2</source>
        <translation>S_norm %1, MFDD %2</translation>
    </message>
    <message>
        <source>Overall</source>
        <translation>Overall</translation>
    </message>
    <message>
        <source>Validity checks: all passed</source>
        <translation>Validity checks: all passed</translation>
    </message>
    <message>
        <source>Validity checks: %1 not passed</source>
        <translation>Validity checks: %1 not passed</translation>
    </message>
    <message>
        <source>Processing</source>
        <translation>Processing</translation>
    </message>
    <message>
        <source>Filtering</source>
        <translation>Filtering</translation>
    </message>
    <message>
        <source>Heading source</source>
        <translation>Heading source</translation>
    </message>
    <message>
        <source>t_r threshold</source>
        <translation>t_r threshold</translation>
    </message>
    <message>
        <source>Log format</source>
        <translation>Log format</translation>
    </message>
    <message>
        <source>First epoch</source>
        <translation>First epoch</translation>
    </message>
    <message>
        <source>Base station message</source>
        <translation>Base station message</translation>
    </message>
    <message>
        <source>Base station from the settings</source>
        <translation>Base station from the settings</translation>
    </message>
    <message>
        <source>From the file</source>
        <translation>From the file</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Unknown</translation>
    </message>
    <message>
        <source>ENU origin</source>
        <translation>ENU origin</translation>
    </message>
    <message>
        <source>Rejected messages</source>
        <translation>Rejected messages</translation>
    </message>
    <message>
        <source>Notes from the evaluation</source>
        <translation>Notes from the evaluation</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Main antenna from the vehicle centre</source>
        <translation>Main antenna from the vehicle centre</translation>
    </message>
    <message>
        <source>%1 ahead, %2 left</source>
        <translation>%1 ahead, %2 left</translation>
    </message>
    <message>
        <source> uphill</source>
        <translation> uphill</translation>
    </message>
    <message>
        <source> downhill</source>
        <translation> downhill</translation>
    </message>
    <message>
        <source>Steepest longitudinal grade (50 m)</source>
        <translation>Steepest longitudinal grade (50 m)</translation>
    </message>
    <message>
        <source>over %1 of track</source>
        <translation>over %1 of track</translation>
    </message>
    <message>
        <source>Deviations from the standard (ISO 15037-2 5.1): %1</source>
        <translation>Deviations from the standard (ISO 15037-2 5.1): %1</translation>
    </message>
    <message>
        <source>Run %1: CONDITIONAL PASS — within the limit, but the uncertainty interval reaches beyond it: %2</source>
        <translation>Run %1: CONDITIONAL PASS — within the limit, but the uncertainty interval reaches beyond it: %2</translation>
    </message>
    <message>
        <source>Run %1: CONDITIONAL FAIL — beyond the limit, but the uncertainty interval reaches inside it: %2</source>
        <translation>Run %1: CONDITIONAL FAIL — beyond the limit, but the uncertainty interval reaches inside it: %2</translation>
    </message>
    <message>
        <source>Standard uncertainty u</source>
        <translation>Standard uncertainty u</translation>
    </message>
    <message>
        <source>Coverage interval, about 95 % (Monte Carlo)</source>
        <translation>Coverage interval, about 95 % (Monte Carlo)</translation>
    </message>
    <message>
        <source>Coverage interval, about 95 % (k = 2)</source>
        <translation>Coverage interval, about 95 % (k = 2)</translation>
    </message>
    <message>
        <source>%1 (%2 %)</source>
        <translation>%1 (%2 %)</translation>
    </message>
    <message>
        <source>Probability that the vehicle conforms</source>
        <translation>Probability that the vehicle conforms</translation>
    </message>
    <message>
        <source>Decision rule</source>
        <translation>Decision rule</translation>
    </message>
    <message>
        <source>Simple acceptance compares the measured value with the limit. With the guard band a verdict is pass or fail only when the whole interval ± U lies on one side of the limit; otherwise it is a conditional pass or conditional fail.</source>
        <translation>Simple acceptance compares the measured value with the limit. With the guard band a verdict is pass or fail only when the whole interval ± U lies on one side of the limit; otherwise it is a conditional pass or conditional fail.</translation>
    </message>
    <message numerus="yes">
        <source>, %n trials</source>
        <translation>
            <numerusform>, %n trial</numerusform>
            <numerusform>, %n trials</numerusform>
        </translation>
    </message>
    <message>
        <source>Measurement uncertainty</source>
        <translation>Measurement uncertainty</translation>
    </message>
    <message>
        <source>U = k·u with k = 2 (about 95 %). Open a figure&apos;s row for its budget.</source>
        <translation>U = k·u with k = 2 (about 95 %). Open a figure&apos;s row for its budget.</translation>
    </message>
    <message>
        <source>S_norm %1 or MFDD %2</source>
        <translation>S_norm %1 or MFDD %2</translation>
    </message>
    <message>
        <source>Test conditions (GB/T 44415-2024 5.1, 5.2.2): none out of range</source>
        <translation>Test conditions (GB/T 44415-2024 5.1, 5.2.2): none out of range</translation>
    </message>
    <message>
        <source>Test conditions (GB/T 44415-2024 5.1, 5.2.2): %1 out of range</source>
        <translation>Test conditions (GB/T 44415-2024 5.1, 5.2.2): %1 out of range</translation>
    </message>
    <message>
        <source>lane departure Δd not evaluable: enter the vehicle&apos;s length and width in the inspection data</source>
        <translation>lane departure Δd not evaluable: enter the vehicle&apos;s length and width in the inspection data</translation>
    </message>
    <message>
        <source>lane departure Δd not evaluable: enter the lane width in the inspection data</source>
        <translation>lane departure Δd not evaluable: enter the lane width in the inspection data</translation>
    </message>
    <message>
        <source>lane departure Δd not evaluable: no stop offset from the baseline (GB/T 44415-2024 7.7.1)</source>
        <translation>lane departure Δd not evaluable: no stop offset from the baseline (GB/T 44415-2024 7.7.1)</translation>
    </message>
    <message>
        <source>lane departure Δd not evaluable: no yaw angle (GB/T 44415-2024 7.6)</source>
        <translation>lane departure Δd not evaluable: no yaw angle (GB/T 44415-2024 7.6)</translation>
    </message>
    <message>
        <source>lane departure Δd not evaluable</source>
        <translation>lane departure Δd not evaluable</translation>
    </message>
    <message>
        <source>brake coordination time t_r not evaluable</source>
        <translation>brake coordination time t_r not evaluable</translation>
    </message>
    <message>
        <source>%1 not evaluable</source>
        <translation>%1 not evaluable</translation>
    </message>
    <message>
        <source>Run %1: valid, not judged — %2</source>
        <translation>Run %1: valid, not judged — %2</translation>
    </message>
    <message>
        <source>not evaluable</source>
        <translation>not evaluable</translation>
    </message>
    <message>
        <source>Correction ΔS = S_norm − S</source>
        <translation>Correction ΔS = S_norm − S</translation>
    </message>
    <message>
        <source>Distance correction from v_a0 = %1 to v&apos;0 = %2</source>
        <translation>Distance correction from v_a0 = %1 to v&apos;0 = %2</translation>
    </message>
    <message>
        <source>Messages from reading the log: %1</source>
        <translation>Messages from reading the log: %1</translation>
    </message>
    <message>
        <source>… and %1 more (brakelab-cli analyze lists them all)</source>
        <translation>… and %1 more (brakelab-cli analyze lists them all)</translation>
    </message>
    <message>
        <source>serial number %1</source>
        <translation>serial number %1</translation>
    </message>
    <message>
        <source>firmware %1</source>
        <translation>firmware %1</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>Receiver</source>
        <translation>Receiver</translation>
    </message>
    <message>
        <source>Not stated in the log</source>
        <translation>Not stated in the log</translation>
    </message>
    <message>
        <source>Constellations and frequencies used</source>
        <translation>Constellations and frequencies used</translation>
    </message>
    <message>
        <source>Validity checks: all recorded ones passed, %1 not recorded</source>
        <translation>Validity checks: all recorded ones passed, %1 not recorded</translation>
    </message>
    <message>
        <source>Coverage interval, about 95 % (from its distribution)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>brakelab::ui::RunListModel</name>
    <message>
        <source>%1, run %2 of this file</source>
        <translation>%1, run %2 of this file</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>File</source>
        <translation>File</translation>
    </message>
    <message>
        <source>v_a0 (%1)</source>
        <translation>v_a0 (%1)</translation>
    </message>
    <message>
        <source>S (m)</source>
        <translation>S (m)</translation>
    </message>
    <message>
        <source>MFDD (m/s²)</source>
        <translation>MFDD (m/s²)</translation>
    </message>
    <message>
        <source>t_r (s)</source>
        <translation>t_r (s)</translation>
    </message>
    <message>
        <source>Δd (m)</source>
        <translation>Δd (m)</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Result</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::SettingsDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Preferences</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Language</translation>
    </message>
    <message>
        <source>None (no verdict)</source>
        <translation>None (no verdict)</translation>
    </message>
    <message>
        <source>Default GB 7258 preset</source>
        <translation>Default GB 7258 preset</translation>
    </message>
    <message>
        <source>Filtering</source>
        <translation>Filtering</translation>
    </message>
    <message>
        <source>km/h (as GB/T 44415)</source>
        <translation>km/h (as GB/T 44415)</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <source>Speed unit</source>
        <translation>Speed unit</translation>
    </message>
    <message>
        <source>latitude, longitude, ellipsoidal height (empty: from the log)</source>
        <translation>latitude, longitude, ellipsoidal height (empty: from the log)</translation>
    </message>
    <message>
        <source>Base station</source>
        <translation>Base station</translation>
    </message>
    <message>
        <source> MB</source>
        <translation> MB</translation>
    </message>
    <message>
        <source>Logs up to this size are stored inside the session file; larger ones are referenced by path and SHA-256.</source>
        <translation>Logs up to this size are stored inside the session file; larger ones are referenced by path and SHA-256.</translation>
    </message>
    <message>
        <source>Embed logs in sessions up to</source>
        <translation>Embed logs in sessions up to</translation>
    </message>
    <message>
        <source>Give latitude, longitude (degrees) and height (m), separated by commas.</source>
        <translation>Give latitude, longitude (degrees) and height (m), separated by commas.</translation>
    </message>
    <message>
        <source>The folder of the station archive (its database and the store of logs and records), or the station&apos;s archive server as postgresql://LOGIN@HOST:PORT/DATABASE. Empty: the folder shown. The environment variable BRAKELAB_ARCHIVE takes precedence.</source>
        <translation>The folder of the station archive (its database and the store of logs and records), or the station&apos;s archive server as postgresql://LOGIN@HOST:PORT/DATABASE. Empty: the folder shown. The environment variable BRAKELAB_ARCHIVE takes precedence.</translation>
    </message>
    <message>
        <source>Archive folder or server</source>
        <translation>Archive folder or server</translation>
    </message>
    <message>
        <source>The station&apos;s archive server that this computer&apos;s archive folder is uploaded to with Sync in the Archive window. The password is not kept here: BrakeLab asks for it (or finds it in ~/.pgpass).</source>
        <translation>The station&apos;s archive server that this computer&apos;s archive folder is uploaded to with Sync in the Archive window. The password is not kept here: BrakeLab asks for it (or finds it in ~/.pgpass).</translation>
    </message>
    <message>
        <source>Station server for sync</source>
        <translation>Station server for sync</translation>
    </message>
    <message>
        <source>Do not write the password into the address: BrakeLab asks for it when the server wants it.</source>
        <translation>Do not write the password into the address: BrakeLab asks for it when the server wants it.</translation>
    </message>
    <message>
        <source>Write the server as postgresql://LOGIN@HOST:PORT/DATABASE.</source>
        <translation>Write the server as postgresql://LOGIN@HOST:PORT/DATABASE.</translation>
    </message>
    <message>
        <source>General</source>
        <translation>General</translation>
    </message>
    <message>
        <source>Law of propagation (GUM, JJF 1059.1)</source>
        <translation>Law of propagation (GUM, JJF 1059.1)</translation>
    </message>
    <message>
        <source>Monte Carlo (JJF 1059.2)</source>
        <translation>Monte Carlo (JJF 1059.2)</translation>
    </message>
    <message>
        <source>Not evaluated</source>
        <translation>Not evaluated</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Method</translation>
    </message>
    <message>
        <source>adaptive (GUM-S1 7.9)</source>
        <translation>adaptive (GUM-S1 7.9)</translation>
    </message>
    <message>
        <source>Monte Carlo trials</source>
        <translation>Monte Carlo trials</translation>
    </message>
    <message>
        <source>Simple acceptance (shared risk)</source>
        <translation>Simple acceptance (shared risk)</translation>
    </message>
    <message>
        <source>Guard band w = U (conditional pass / fail)</source>
        <translation>Guard band w = U (conditional pass / fail)</translation>
    </message>
    <message>
        <source>ILAC-G8:09/2019: with simple acceptance the measured value is compared with the limit; with the guard band a verdict is pass or fail only when the whole interval ± U is on one side of the limit.</source>
        <translation>ILAC-G8:09/2019: with simple acceptance the measured value is compared with the limit; with the guard band a verdict is pass or fail only when the whole interval ± U is on one side of the limit.</translation>
    </message>
    <message>
        <source>Decision rule</source>
        <translation>Decision rule</translation>
    </message>
    <message>
        <source>Receiver calibration certificate (maximum permissible errors)</source>
        <translation>Receiver calibration certificate (maximum permissible errors)</translation>
    </message>
    <message>
        <source> km/h</source>
        <translation> km/h</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source> µs</source>
        <translation> µs</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Speed</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Heading</source>
        <translation>Heading</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Time</translation>
    </message>
    <message>
        <source>to</source>
        <translation>to</translation>
    </message>
    <message>
        <source>Pedal switch delay (5.4.2.3)</source>
        <translation>Pedal switch delay (5.4.2.3)</translation>
    </message>
    <message>
        <source>Receiver noise</source>
        <translation>Receiver noise</translation>
    </message>
    <message>
        <source>Estimated from each run&apos;s own data</source>
        <translation>Estimated from each run&apos;s own data</translation>
    </message>
    <message>
        <source>Position σ per axis</source>
        <translation>Position σ per axis</translation>
    </message>
    <message>
        <source>Height σ</source>
        <translation>Height σ</translation>
    </message>
    <message>
        <source>Speed σ</source>
        <translation>Speed σ</translation>
    </message>
    <message>
        <source>Heading σ</source>
        <translation>Heading σ</translation>
    </message>
    <message>
        <source>Table 1 values</source>
        <translation>Table 1 values</translation>
    </message>
    <message>
        <source>The maximum permissible errors of GB/T 44415-2024 Table 1 and the pedal delay of 5.4.2.3; noise estimated from the data.</source>
        <translation>The maximum permissible errors of GB/T 44415-2024 Table 1 and the pedal delay of 5.4.2.3; noise estimated from the data.</translation>
    </message>
    <message>
        <source>Measurement uncertainty</source>
        <translation>Measurement uncertainty</translation>
    </message>
    <message>
        <source>none: tests are archived unsigned</source>
        <translation>none: tests are archived unsigned</translation>
    </message>
    <message>
        <source>The station&apos;s key file (made with &apos;brakelab-cli keygen -o FILE&apos;): every test saved to the archive is signed with it. It must be readable by its owner only.</source>
        <translation>The station&apos;s key file (made with &apos;brakelab-cli keygen -o FILE&apos;): every test saved to the archive is signed with it. It must be readable by its owner only.</translation>
    </message>
    <message>
        <source>Station key file</source>
        <translation>Station key file</translation>
    </message>
    <message>
        <source>System (%1)</source>
        <translation>System (%1)</translation>
    </message>
    <message>
        <source>A receiver profile tells BrakeLab how to read a sentence of the station&apos;s own instrument: which field holds the pedal event&apos;s time, and optionally position, speed, heading and fix quality. The profiles listed here are used whenever a log is opened and while recording live.</source>
        <translation>A receiver profile tells BrakeLab how to read a sentence of the station&apos;s own instrument: which field holds the pedal event&apos;s time, and optionally position, speed, heading and fix quality. The profiles listed here are used whenever a log is opened and while recording live.</translation>
    </message>
    <message>
        <source>Import…</source>
        <translation>Import…</translation>
    </message>
    <message>
        <source>Add a receiver profile (a JSON file, docs/receiver-profile.md); it is kept in this station&apos;s settings.</source>
        <translation>Add a receiver profile (a JSON file, docs/receiver-profile.md); it is kept in this station&apos;s settings.</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Remove</translation>
    </message>
    <message>
        <source>Receivers</source>
        <translation>Receivers</translation>
    </message>
    <message>
        <source>Import receiver profile</source>
        <translation>Import receiver profile</translation>
    </message>
    <message>
        <source>Receiver profiles (*.json)</source>
        <translation>Receiver profiles (*.json)</translation>
    </message>
    <message>
        <source>(a profile this version cannot read)</source>
        <translation>(a profile this version cannot read)</translation>
    </message>
    <message>
        <source>%1 — sentences %2</source>
        <translation>%1 — sentences %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <source>%1 (%2) — sentences %3</source>
        <translation>%1 (%2) — sentences %3</translation>
    </message>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>%1 cannot be read: %2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Instruments</source>
        <translation>Instruments</translation>
    </message>
    <message>
        <source>Fingerprint %1. Protected by a passphrase.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fingerprint %1. Stored without a passphrase: whoever copies the file can seal records.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change passphrase…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protect with a passphrase…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connection to the station server</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Certificates (*.crt *.pem);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Station&apos;s CA certificate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The station&apos;s CA certificate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The certificate of the station&apos;s own certificate authority (sslrootcert): the server must show a certificate it signed, for the host name of the address.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This computer&apos;s certificate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A certificate the station issued to this computer&apos;s login (sslcert); optional.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Its key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The key of this computer&apos;s certificate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keys (*.key *.pem);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The private key of that certificate (sslkey), readable by its owner only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The station&apos;s CA certificate protects against a machine that pretends to be the station&apos;s server (on the Wi-Fi of the test track, say): BrakeLab connects only to the server whose certificate the station signed, and the connection is encrypted, so nobody on the network reads the password or the tests, or changes them on the way. A server on another computer is not connected to without it. This computer&apos;s certificate and its key log in instead of a password; whoever copies the key can log in as this computer, so it must be readable by you only. A server on this computer needs none of them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Archive</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>brakelab::ui::SpeedChart</name>
    <message>
        <source>Speed</source>
        <translation>Speed</translation>
    </message>
    <message>
        <source>Deceleration (filtered)</source>
        <translation>Deceleration (filtered)</translation>
    </message>
    <message>
        <source>75 % MFDD</source>
        <translation>75 % MFDD</translation>
    </message>
    <message>
        <source>Time after pedal (s)</source>
        <translation>Time after pedal (s)</translation>
    </message>
    <message>
        <source>Time since first epoch (s)</source>
        <translation>Time since first epoch (s)</translation>
    </message>
    <message>
        <source>Speed (%1)</source>
        <translation>Speed (%1)</translation>
    </message>
    <message>
        <source>Deceleration (m/s²)</source>
        <translation>Deceleration (m/s²)</translation>
    </message>
    <message>
        <source>Run %1</source>
        <translation>Run %1</translation>
    </message>
    <message>
        <source>t = %1   v = %2</source>
        <translation>t = %1   v = %2</translation>
    </message>
    <message>
        <source>   a = %1</source>
        <translation>   a = %1</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::TrajectoryChart</name>
    <message>
        <source>East (m)</source>
        <translation>East (m)</translation>
    </message>
    <message>
        <source>North (m)</source>
        <translation>North (m)</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Path</translation>
    </message>
    <message>
        <source>Baseline</source>
        <translation>Baseline</translation>
    </message>
    <message>
        <source>Virtual lane</source>
        <translation>Virtual lane</translation>
    </message>
    <message>
        <source>Vehicle at stop</source>
        <translation>Vehicle at stop</translation>
    </message>
    <message>
        <source>Outside the lane</source>
        <translation>Outside the lane</translation>
    </message>
    <message>
        <source>E = %1   N = %2</source>
        <translation>E = %1   N = %2</translation>
    </message>
    <message>
        <source>Lateral deviation</source>
        <translation>Lateral deviation</translation>
    </message>
    <message>
        <source>Lateral path deviation %1; lane departure Δd %2</source>
        <translation>Lateral path deviation %1; lane departure Δd %2</translation>
    </message>
    <message>
        <source>End of log, no stop</source>
        <translation>End of log, no stop</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::Units</name>
    <message>
        <source>%1 days</source>
        <translation>%1 days</translation>
    </message>
    <message>
        <source>%1 frequency bands</source>
        <translation>%1 frequency bands</translation>
    </message>
    <message>
        <source>%1 items</source>
        <translation>%1 items</translation>
    </message>
</context>
</TS>
